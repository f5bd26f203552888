#!/usr/bin/env bash
# `pace render --shading speed` against a hand-worked closed form: a ball on a straight 8-unit path
# with sine ease-in-out timing over frames 1-9, s(f) = L (1 − cos(π (f − 1) / 8)) / 2, so its speed
# at frame f is s(f + 1) − s(f) (the last frame: the step into it) and its mean over the 8 steps is
# L / 8. Its pixels must be the colour map at speed / mean − 1, the map written here from its
# documented definition (docs/images.md: five sRGB stops, linear between them, 0.5 + (speed/mean − 1)
# clamped to [0, 1]), not pace's; a still box must be grey; the legend must be in the corner, in
# PNG and EXR frames. And --shading with an unknown word: exit 2, one line, nothing written.
# Usage: speed_shading_cli_test.sh PACE_BINARY SOURCE_DIR
set -euo pipefail
pace=$1
source "$(dirname "$0")/cli_test_lib.sh"
export PYTHONPATH="$(dirname "$0")${PYTHONPATH:+:$PYTHONPATH}"

# Top view: 96 px over 12 units (8 px a unit), image x = 8 (x + 6), image y = 8 (z + 6).
cat > "$work/eased.json" <<'JSON'
{
  "fps": 24,
  "frames": {"start": 1, "end": 9},
  "image": {"width": 96, "height": 96, "samples": 1},
  "camera": {"projection": "orthographic", "position": [0, 10, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "height": 12},
  "lights": [{"type": "ambient", "color": [1, 1, 1]}],
  "objects": [
    {"name": "ball", "shape": "sphere", "radius": 1, "color": [0.2, 0.2, 0.9],
     "position": {"path": {"type": "catmull-rom", "points": [[-4, 0, 0], [4, 0, 0]]},
                  "timing": {"type": "ease-in-out", "ease": "sine"}}},
    {"name": "post", "shape": "box", "size": [1.5, 1.5, 1.5], "color": [1, 0, 0], "position": [0, 0, 4]}
  ]
}
JSON
"$pace" render "$work/eased.json" --shading speed -o "$work/png/e.####.png" --quiet
"$pace" render "$work/eased.json" --shading speed --frames 3 -o "$work/exr/e.####.exr" --quiet
"$pace" render "$work/eased.json" --frames 3 -o "$work/lit/e.####.png" --quiet

check "each frame's ball is the colour map at speed/mean - 1, the post grey, the legend in the corner" \
  /usr/bin/python3 - "$work" <<'PY'
import math, sys
import OpenImageIO as oiio
work = sys.argv[1]
stops = [(0.20, 0.30, 1.00), (0.10, 0.85, 1.00), (0.15, 0.90, 0.25), (1.00, 0.90, 0.10), (1.00, 0.15, 0.10)]
def ramp(x):
    x = min(max(x, 0.0), 1.0) * 4
    low = min(int(x), 3)
    f = x - low
    return tuple(a * (1 - f) + b * f for a, b in zip(stops[low], stops[low + 1]))
length, steps = 8.0, 8
s = lambda f: length * (1 - math.cos(math.pi * (f - 1) / steps)) / 2
speed = lambda f: s(f + 1) - s(f) if f < 9 else s(9) - s(8)
mean = length / steps
def pixels(path):
    image = oiio.ImageBuf(path)
    return image.get_pixels(oiio.FLOAT)
bad = []
for f in range(1, 10):
    p = pixels(f"{work}/png/e.{f:04d}.png")
    expected = ramp(0.5 + (speed(f) / mean - 1))
    x = int(8 * (-4 + s(f) + 6))  # the ball's centre, image x
    got = p[48, x, :3]
    if max(abs(g - e) for g, e in zip(got, expected)) > 1.5 / 255:
        bad.append(f"frame {f}: ball {tuple(round(float(g), 3) for g in got)}, expected {tuple(round(e, 3) for e in expected)}")
    post = p[80, 48, :3]
    if max(abs(v - 0.5) for v in post) > 1.5 / 255:
        bad.append(f"frame {f}: post {post}, expected grey 0.5")
    # The legend: its bar's two ends are the map's ends, over the background.
    row = p[6, :, :3]
    blue = [i for i in range(40) if max(abs(row[i][c] - ramp(0)[c]) for c in range(3)) < 3 / 255]
    red = [i for i in range(40) if max(abs(row[i][c] - ramp(1)[c]) for c in range(3)) < 3 / 255]
    if not blue or not red or not min(blue) < max(red):
        bad.append(f"frame {f}: no legend bar from blue to red in the top-left corner")
# Frames 1 and 8-9 are at the map's ends, 3 in between: the cases cover clamping and the middle.
assert ramp(0.5 + speed(1) / mean - 1) == ramp(0) and 0 < 0.5 + speed(3) / mean - 1 < 1
# EXR: linear light, the same colours decoded from sRGB, the legend too.
decode = lambda c: c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4
e = pixels(f"{work}/exr/e.0003.exr")
x = int(8 * (-4 + s(3) + 6))
expected = [decode(c) for c in ramp(0.5 + (speed(3) / mean - 1))]
if max(abs(g - w) for g, w in zip(e[48, x, :3], expected)) > 0.004:
    bad.append(f"EXR frame 3: ball {e[48, x, :3]}, expected {expected}")
if not any(max(abs(e[6, i, c] - decode(ramp(0)[c])) for c in range(3)) < 0.01 for i in range(40)):
    bad.append("EXR frame 3: no legend")
# Without --shading the ball has its own colour (the scene's blue, lit) and the post its red.
lit = pixels(f"{work}/lit/e.0003.png")
if not (lit[80, 48, 0] > 0.9 and lit[80, 48, 1] < 0.1):
    bad.append("lit frame: the post is not its own red")
print("\n".join(bad) or "all frames as computed by hand")
sys.exit(1 if bad else 0)
PY

check "--shading with an unknown word: exit 2" \
  test "$(exit_code "$pace" render "$work/eased.json" --shading sped -o "$work/refused/e.####.png")" -eq 2
check "  ... one line naming it, with the likely word" bash -c \
  "test \$(wc -l < '$work/stderr') -eq 1 && grep -q -- '--shading: unknown value \"sped\" (did you mean \"speed\"?)' '$work/stderr'"
check "  ... nothing written" none_match "$work/refused/*"
check "render --help describes --shading" bash -c "'$pace' render --help | grep -q -- '--shading'"
finish
