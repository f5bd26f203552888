#!/usr/bin/env bash
# `pace speed --from-frames` on pace's own frames: a ball eased along a curve under a perspective
# camera, rendered with its Cryptomatte; the steps of its matte's coverage-weighted centre agree
# with `pace speed --json`'s screen steps — the camera's analytic projection of the ball's centre,
# a path independent of the pixels — each within 5 % of the step, or 0.05 px where the step is
# under 1 px, on every frame but the last (which has no step); and the centres themselves within
# 0.04 px of the projected ones (the outline's perspective offset, f·tan(θ)·(r/d)², is up to
# 0.012 px here; the rest is edge sampling; a centre unweighted by coverage is 0.19 px off and
# fails, though its steps pass: the ball's matte is symmetric). Also: the report's shape is pace
# speed's, --check-uniform judges the screen steps, the frames' FramesPerSecond gives the times.
# Usage: speed_from_frames_cli_test.sh PACE
set -euo pipefail
pace=$1
source "$(dirname "$0")/cli_test_lib.sh"

# A small ball far from a narrow camera: its matte's centre is within a few hundredths of a pixel
# of its projected centre (the perspective offset of a sphere's outline grows with its angular
# size squared), and 64 samples per pixel leave the edge coverage's rounding well under that (about
# 0.01 px; at 16 samples a step under 1 px came within 0.04 px of its tolerance of 0.05).
cat > "$work/eased.json" <<'JSON'
{"fps": 25, "frames": {"start": 1, "end": 30}, "image": {"width": 320, "height": 180, "samples": 64},
 "camera": {"projection": "perspective", "position": [0, 6, 40], "look_at": [0, 0, 0], "fov_y": 18},
 "lights": [{"type": "ambient", "color": [1, 1, 1]}],
 "objects": [{"name": "ball", "shape": "sphere", "radius": 0.35, "color": [1, 0.5, 0.2],
   "position": {"path": {"type": "catmull-rom", "points": [[-5, -1, 3], [-1, 1.5, 0], [2, -1, -2], [5, 1, -6]]},
                "timing": {"type": "ease-in-out"}}},
  {"name": "box", "shape": "box", "size": [1, 1, 1], "color": [0.3, 0.3, 0.9], "position": [0, -2.5, -4]}]}
JSON
"$pace" render "$work/eased.json" --aov cryptomatte -o "$work/f/eased.####.exr" --quiet
"$pace" speed "$work/eased.json" --object ball --json > "$work/analytic.json"
"$pace" speed --from-frames "$work/f/eased.####.exr" --object ball --json > "$work/pixels.json"

check "the matte's screen steps are pace speed's (5 % of the step, 0.05 px under 1 px)" /usr/bin/python3 - "$work/analytic.json" "$work/pixels.json" <<'PY'
import json, sys
analytic = json.load(open(sys.argv[1]))["objects"][0]
pixels = json.load(open(sys.argv[2]))["objects"][0]
a, p = analytic["frames"], pixels["frames"]
assert [f["frame"] for f in a] == [f["frame"] for f in p] == list(range(1, 31)), "frames"
worst, small, large = 0.0, 0, 0
for fa, fp in zip(a[:-1], p[:-1]):
    expected, measured = fa["screen_step"], fp["screen_step"]
    tolerance = 0.05 if expected < 1 else 0.05 * expected
    worst = max(worst, abs(measured - expected) / tolerance)
    small, large = small + (expected < 1), large + (expected >= 1)
    if abs(measured - expected) > tolerance:
        sys.exit(f"frame {fa['frame']}: step {measured:.4f} px from the pixels, {expected:.4f} px projected")
print(f"{small} steps under 1 px, {large} over; worst error {worst:.2f} of its tolerance")
# Uneven: the eased steps run from under a pixel to many.
assert small >= 2 and large >= 10 and max(f["screen_step"] for f in a) > 8, (small, large)
PY

check "the matte's centres are pace speed's projected centres (0.04 px) on every frame" /usr/bin/python3 - "$work/analytic.json" "$work/pixels.json" <<'PY'
import json, sys
a, p = (json.load(open(path))["objects"][0]["frames"] for path in sys.argv[1:3])
worst = max(max(abs(x - y) for x, y in zip(fa["screen"], fp["screen"])) for fa, fp in zip(a, p))
print(f"worst {worst:.4f} px")
sys.exit(0 if worst <= 0.04 else 1)
PY

check "the report has pace speed's shape: the same keys, the frames' rate, screen steps" /usr/bin/python3 - "$work/analytic.json" "$work/pixels.json" <<'PY'
import json, sys
analytic, pixels = (json.load(open(path)) for path in sys.argv[1:3])
assert analytic.keys() == pixels.keys(), (analytic.keys(), pixels.keys())
a, p = analytic["objects"][0], pixels["objects"][0]
assert a.keys() == p.keys() and a["summary"].keys() == p["summary"].keys(), (a.keys(), p.keys())
assert all(fa.keys() == fp.keys() for fa, fp in zip(a["frames"], p["frames"]))
assert p["steps"] == "screen-distance" and p["timing"] == "from-frames", (p["steps"], p["timing"])
assert all(abs(fp["time"] - (fp["frame"] - 1) / 25) < 1e-12 for fp in p["frames"]), "25 fps from the frames"
assert all(fp["step"] == fp["screen_step"] and fp["position"][:2] == fp["screen"] for fp in p["frames"])
steps = [f["screen_step"] for f in p["frames"][:-1]]
mean = sum(steps) / len(steps)
cv = (sum((s - mean) ** 2 for s in steps) / len(steps)) ** 0.5 / mean
assert abs(p["summary"]["cv"] - cv) < 1e-9 * cv, (p["summary"]["cv"], cv)
print(f"cv of the screen steps {cv:.4f}")
PY

check "--check-uniform judges the screen steps: exit 1 under their cv, 0 over it" bash -c "
  test \"\$(\"$pace\" speed --from-frames '$work/f/eased.####.exr' --object ball --check-uniform 0.1 > /dev/null 2>&1; echo \$?)\" -eq 1 &&
  \"$pace\" speed --from-frames '$work/f/eased.####.exr' --object ball --check-uniform 5 > /dev/null"
check "the table names the steps as pixels on screen" bash -c "
  \"$pace\" speed --from-frames '$work/f/eased.####.exr' --object ball --frames 1-5 | grep -q 'steps are screen distances in pixels'"
check "--plot draws the screen speeds" bash -c "
  \"$pace\" speed --from-frames '$work/f/eased.####.exr' --object ball --plot '$work/plot.png' > /dev/null &&
  oiiotool --info '$work/plot.png' | grep -q '900 x  500'"
check "a bad input prints nothing on stdout" bash -c "
  test -z \"\$(\"$pace\" speed --from-frames '$work/f/eased.####.exr' --object bal --json 2>/dev/null)\""
finish
