#!/usr/bin/env bash
# `pace render --aov` end to end: the channels and their types as OpenImageIO reads them, the
# motion pass against `pace speed --json`'s screen steps, the last frame's zero motion, byte
# identity across thread counts, --skip-existing, and the refusals (exit 2, one line, nothing
# written). Usage: aov_cli_test.sh PACE SOURCE_DIR
set -euo pipefail
pace=$1
source_dir=$2
scenes=$source_dir/scenes
source "$(dirname "$0")/cli_test_lib.sh"
export PYTHONPATH="$(dirname "$0")${PYTHONPATH:+:$PYTHONPATH}"

# Refusals: nothing is written.
check "--aov with PNG output: exit 2" test "$(exit_code "$pace" render "$scenes/ball_parametric_top.json" --frames 1 --aov depth -o "$work/refused/p.####.png")" -eq 2
check "  ... one line saying passes need EXR" bash -c "test \$(wc -l < '$work/stderr') -eq 1 && grep -q 'passes need EXR output' '$work/stderr'"
for lossy in pxr24 b44 dwaa; do
  check "--aov with --exr-compression $lossy: exit 2" test "$(exit_code "$pace" render "$scenes/ball_parametric_top.json" --frames 1 --aov normal --exr-compression $lossy -o "$work/refused/p.####.exr")" -eq 2
  check "  ... one line naming $lossy as lossy" bash -c "test \$(wc -l < '$work/stderr') -eq 1 && grep -q -- '--exr-compression $lossy is lossy' '$work/stderr'"
done
check "an unknown pass: exit 2" test "$(exit_code "$pace" render "$scenes/ball_parametric_top.json" --frames 1 --aov depth,velocity -o "$work/refused/p.####.exr")" -eq 2
check "  ... one line naming it" bash -c "test \$(wc -l < '$work/stderr') -eq 1 && grep -q 'unknown pass \"velocity\"' '$work/stderr'"
check "nothing was written" none_match "$work/refused/*"

# The channels: R, G, B, A half, then the passes 32-bit float.
"$pace" render "$scenes/ball_parametric_top.json" --frames 1-4,25 --samples 4 --aov depth,normal,motion -o "$work/top/b.####.exr" --quiet
check "the channel list and types" bash -c "oiiotool --info -v '$work/top/b.0001.exr' | grep -q 'channel list: R (half), G (half), B (half), A (half), Z (float), N.X (float), N.Y (float), N.Z (float), motion.X (float), motion.Y (float)'"

# A perspective scene with one ball on a straight line, the camera far enough that the ball's
# surface points (nearer the camera than its centre by up to its radius) move within 2 % of the centre.
cat > "$work/line.json" <<'JSON'
{"fps": 24, "frames": {"start": 1, "end": 6}, "image": {"width": 320, "height": 180, "samples": 4},
 "camera": {"projection": "perspective", "position": [0, 4, 30], "look_at": [0, 0, 0], "fov_y": 20},
 "lights": [{"type": "ambient", "color": [1, 1, 1]}],
 "objects": [{"name": "ball", "shape": "sphere", "radius": 0.4, "color": [1, 0.5, 0.2],
   "position": {"path": {"type": "catmull-rom", "points": [[-4, 0, 2], [4, 0, -3]]}, "timing": {"type": "ease-in-out"}}}]}
JSON
"$pace" render "$work/line.json" --aov motion -o "$work/line/b.####.exr" --quiet

# The mean motion over the pixels the ball covers fully against pace speed's screen[f+1] - screen[f].
motion_agrees() {  # SCENE PATTERN_PREFIX FRAMES...
  local scene=$1 prefix=$2; shift 2
  "$pace" speed "$scene" --object ball --json > "$work/speed.json"
  /usr/bin/python3 - "$work/speed.json" "$prefix" "$@" <<'PY'
import json, sys
from exr_pixels import read_channels
speed = json.load(open(sys.argv[1]))["objects"][0]["frames"]
screen = {f["frame"]: f["screen"] for f in speed}
ok = True
for frame in map(int, sys.argv[3:]):
    _, _, c = read_channels(f"{sys.argv[2]}.{frame:04d}.exr")
    full = [i for i, a in enumerate(c["A"]) if a == 1.0]
    mean = [sum(c[n][i] for i in full) / len(full) for n in ("motion.X", "motion.Y")]
    step = [screen[frame + 1][k] - screen[frame][k] for k in (0, 1)]
    length = (step[0] ** 2 + step[1] ** 2) ** 0.5
    good = all(abs(m - s) <= 0.05 + 0.03 * length for m, s in zip(mean, step))
    print(f"frame {frame}: {len(full)} pixels, mean motion {mean[0]:.4f} {mean[1]:.4f}, speed's step {step[0]:.4f} {step[1]:.4f}")
    ok = ok and good and len(full) > 20 and length > 1
sys.exit(0 if ok else 1)
PY
}
check "orthographic: mean motion = pace speed's screen step" motion_agrees "$scenes/ball_parametric_top.json" "$work/top/b" 1 2 3 4
check "perspective: mean motion = pace speed's screen step" motion_agrees "$work/line.json" "$work/line/b" 1 2 3 4 5
check "the range's last frame has no motion" /usr/bin/python3 - "$work/top/b.0025.exr" "$work/line/b.0006.exr" <<'PY'
import sys
from exr_pixels import read_channels
for path in sys.argv[1:]:
    _, _, c = read_channels(path)
    assert sum(c["A"]) > 20 and all(v == 0 for v in c["motion.X"] + c["motion.Y"]), path
PY

# Deterministic: byte-identical on 1 and 4 threads, with motion blur.
for threads in 1 4; do
  "$pace" render "$work/line.json" --frames 2-3 --shutter 0.5 --threads $threads --aov depth,normal,motion -o "$work/t$threads/b.####.exr" --quiet
done
check "1 and 4 threads: byte-identical frames" bash -c "cmp '$work/t1/b.0002.exr' '$work/t4/b.0002.exr' && cmp '$work/t1/b.0003.exr' '$work/t4/b.0003.exr'"

# --skip-existing redoes only the missing frame, the same bytes as before.
cp "$work/line/b.0003.exr" "$work/frame3.exr"
rm "$work/line/b.0003.exr"
touch -d '2001-01-01' "$work/line/b.0002.exr"
"$pace" render "$work/line.json" --aov motion -o "$work/line/b.####.exr" --skip-existing --quiet
check "--skip-existing: the missing frame again, byte-identical" cmp "$work/line/b.0003.exr" "$work/frame3.exr"
check "  ... the others kept" test "$(stat -c %Y "$work/line/b.0002.exr")" -lt 1000000000
# A frame on disk without the passes asked for is rendered again.
"$pace" render "$work/line.json" --frames 4 -o "$work/line/b.####.exr" --quiet
"$pace" render "$work/line.json" --aov motion -o "$work/line/b.####.exr" --skip-existing --quiet
check "--skip-existing: a frame without the passes is redone" bash -c "oiiotool --info -v '$work/line/b.0004.exr' | grep -q 'motion.X'"
check "  ... the complete ones still kept" test "$(stat -c %Y "$work/line/b.0002.exr")" -lt 1000000000

# Cryptomatte: the header as the specification names it (hash and key checked by a MurmurHash3
# written here), each object's (or material's) matte, and the mattes summing to alpha in every pixel.
# Usage: crypto_check.py EXR LAYER NAME,NAME,...
cat > "$work/crypto_check.py" <<'PY'
import json, re, struct, subprocess, sys
from exr_pixels import read_channels

def murmur3(data, seed=0):
    data = data.encode()
    rotl = lambda x, r: ((x << r) | (x >> (32 - r))) & 0xffffffff
    mix = lambda k: (rotl((k * 0xcc9e2d51) & 0xffffffff, 15) * 0x1b873593) & 0xffffffff
    h = seed
    whole = len(data) // 4 * 4
    for i in range(0, whole, 4):
        h = (rotl(h ^ mix(int.from_bytes(data[i:i + 4], "little")), 13) * 5 + 0xe6546b64) & 0xffffffff
    if len(data) > whole:
        h ^= mix(int.from_bytes(data[whole:], "little"))
    h ^= len(data)
    h = ((h ^ (h >> 16)) * 0x85ebca6b) & 0xffffffff
    h = ((h ^ (h >> 13)) * 0xc2b2ae35) & 0xffffffff
    return h ^ (h >> 16)

def id_bits(name):
    h = murmur3(name)
    exponent = min(max((h >> 23) & 0xff, 1), 254)
    return (h & 0x807fffff) | (exponent << 23)

assert murmur3("The quick brown fox jumps over the lazy dog", 0x9747b28c) == 0x2FA826CD
assert "%08x" % id_bits("bunny") == "13851a76"  # the specification's example
path, layer, names = sys.argv[1], sys.argv[2], sys.argv[3].split(",")
info = subprocess.run(["oiiotool", "--info", "-v", path], check=True, capture_output=True, text=True).stdout
key = "%08x" % murmur3(layer)
key = key[:7]
attribute = lambda name: re.search(r"cryptomatte/%s/%s: \"(.*)\"\n" % (key, name), info).group(1)
assert attribute("name") == layer and attribute("hash") == "MurmurHash3_32"
assert attribute("conversion") == "uint32_to_float32"
manifest = json.loads(attribute("manifest"))
assert manifest == {n: "%08x" % id_bits(n) for n in names}, manifest
_, _, c = read_channels(path)
ids = {n: struct.unpack("<f", struct.pack("<I", id_bits(n)))[0] for n in manifest}
ranks = [(f"{layer}{r // 2:02d}." + "RB"[r % 2], f"{layer}{r // 2:02d}." + "GA"[r % 2]) for r in range(6)]
matte = {n: [0.0] * len(c["A"]) for n in ids}
for p, alpha in enumerate(c["A"]):
    total = 0.0
    for id_channel, coverage_channel in ranks:
        coverage = c[coverage_channel][p]
        total += coverage
        for n, value in ids.items():
            if coverage > 0 and c[id_channel][p] == value:
                matte[n][p] += coverage
    assert abs(total - alpha) < 1e-3, (p, total, alpha)
for n in ids:
    assert sum(matte[n]) > 100, n
assert abs(sum(map(sum, matte.values())) - sum(c["A"])) < 0.5
PY
"$pace" render "$scenes/side_by_side.json" --frames 7 --samples 4 --aov cryptomatte -o "$work/crypto/s.####.exr" --quiet
check "CryptoObject: header, manifest and mattes summing to alpha" \
  /usr/bin/python3 "$work/crypto_check.py" "$work/crypto/s.0007.exr" CryptoObject parametric,constant_speed
check "  ... no CryptoMaterial layer for a scene whose shapes have no materials" \
  bash -c "! oiiotool --info -v '$work/crypto/s.0007.exr' | grep -q CryptoMaterial"
# A glTF asset with two materials: both layers, the materials named as the asset names them.
asset=$source_dir/tests/gltf/assets/hierarchy.glb
"$pace" render "$asset" --frames 5 --samples 4 --shutter 0.5 --aov cryptomatte -o "$work/crypto/h.####.exr" --quiet
check "the asset's materials are checker and grey" /usr/bin/python3 - "$asset" <<'PY'
import json, struct, sys
data = open(sys.argv[1], "rb").read()
length = struct.unpack("<I", data[12:16])[0]
names = sorted(m["name"] for m in json.loads(data[20:20 + length])["materials"])
sys.exit(0 if names == ["checker", "grey"] else 1)
PY
check "CryptoMaterial: header, manifest and mattes summing to alpha" \
  /usr/bin/python3 "$work/crypto_check.py" "$work/crypto/h.0005.exr" CryptoMaterial checker,grey

finish
