#!/usr/bin/env bash
# Blender's compositor (the Cryptomatte node, background mode) picks each object's matte from a
# pace EXR, and it matches pace's own coverage of that object (IoU = Σ min / Σ max >= 0.99).
# Exits 77 when Blender is not installed. Usage: cryptomatte_blender_test.sh PACE SOURCE_DIR
set -euo pipefail
pace=$1
source_dir=$2
source "$(dirname "$0")/cli_test_lib.sh"
export PYTHONPATH="$(dirname "$0")${PYTHONPATH:+:$PYTHONPATH}"
blender=$source_dir/tests/blender/blender.sh
command -v blender > /dev/null || { echo "SKIP: blender not found (scripts/setup.sh --test installs it)"; exit 77; }

"$pace" render "$source_dir/scenes/side_by_side.json" --frames 9 --samples 8 --shutter 0.5 --aov cryptomatte \
  -o "$work/s.####.exr" --quiet
for name in parametric constant_speed; do
  bash "$blender" --python "$source_dir/tests/blender/cryptomatte_pick.py" -- "$work/s.0009.exr" "$name" \
    "$work/blender_$name.exr" 640 360 > "$work/blender.log" 2>&1 || { cat "$work/blender.log"; exit 1; }
  check "Blender's matte of $name is pace's (IoU >= 0.99)" /usr/bin/python3 - "$work/s.0009.exr" "$work/blender_$name.exr" "$name" <<'PY'
import json, re, struct, sys
from exr_pixels import read_channels
_, _, pace = read_channels(sys.argv[1])
_, _, blender = read_channels(sys.argv[2])
name = sys.argv[3]
import OpenImageIO as oiio
spec = oiio.ImageInput.open(sys.argv[1]).spec()
manifest = json.loads(next(a.value for a in spec.extra_attribs if a.name.endswith("/manifest")))
wanted = struct.unpack(">f", bytes.fromhex(manifest[name]))[0]
own = [0.0] * len(pace["A"])
for group in ("00", "01", "02"):
    for id_channel, coverage_channel in (("R", "G"), ("B", "A")):
        ids, coverages = pace[f"CryptoObject{group}.{id_channel}"], pace[f"CryptoObject{group}.{coverage_channel}"]
        for p, (i, c) in enumerate(zip(ids, coverages)):
            if i == wanted:
                own[p] += c
picked = blender["R"]
union = sum(max(a, b) for a, b in zip(own, picked))
iou = sum(min(a, b) for a, b in zip(own, picked)) / union
print(f"{name}: pace's matte {sum(own):.1f} px, Blender's {sum(picked):.1f} px, IoU {iou:.5f}")
sys.exit(0 if union > 50 and iou >= 0.99 else 1)
PY
done
finish
