#!/usr/bin/env bash
# Blender's compositor (the Cryptomatte node, background mode) picks each object's matte from a
# pace EXR, and it matches pace's own coverage of that object (IoU = Σ min / Σ max >= 0.99); and
# each material's matte (CryptoMaterial) from a glTF asset with two materials.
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
"$pace" render "$source_dir/tests/gltf/assets/hierarchy.glb" --frames 5 --samples 8 --shutter 0.5 \
  --aov cryptomatte -o "$work/h.####.exr" --quiet
for case in "s.0009.exr parametric CryptoObject" "s.0009.exr constant_speed CryptoObject" \
  "h.0005.exr checker CryptoMaterial" "h.0005.exr grey CryptoMaterial"; do
  read -r frame name layer <<< "$case"
  bash "$blender" --python "$source_dir/tests/blender/cryptomatte_pick.py" -- "$work/$frame" "$name" \
    "$work/blender_$name.exr" 640 360 "$layer" > "$work/blender.log" 2>&1 || { cat "$work/blender.log"; exit 1; }
  check "Blender's $layer matte of $name is pace's (IoU >= 0.99)" /usr/bin/python3 - "$work/$frame" \
    "$work/blender_$name.exr" "$name" "$layer" <<'PY'
import json, re, struct, sys
from exr_pixels import read_channels
_, _, pace = read_channels(sys.argv[1])
_, _, blender = read_channels(sys.argv[2])
name, layer = sys.argv[3], sys.argv[4]
import OpenImageIO as oiio
spec = oiio.ImageInput.open(sys.argv[1]).spec()
attributes = {a.name: a.value for a in spec.extra_attribs}
key = next(k.split("/")[1] for k, v in attributes.items() if k.endswith("/name") and v == layer)
manifest = json.loads(attributes[f"cryptomatte/{key}/manifest"])
wanted = struct.unpack(">f", bytes.fromhex(manifest[name]))[0]
own = [0.0] * len(pace["A"])
for group in ("00", "01", "02"):
    for id_channel, coverage_channel in (("R", "G"), ("B", "A")):
        ids, coverages = pace[f"{layer}{group}.{id_channel}"], pace[f"{layer}{group}.{coverage_channel}"]
        for p, (i, c) in enumerate(zip(ids, coverages)):
            if i == wanted:
                own[p] += c
picked = blender["R"]
union = sum(max(a, b) for a, b in zip(own, picked))
iou = sum(min(a, b) for a, b in zip(own, picked)) / union
print(f"{layer} {name}: pace's matte {sum(own):.1f} px, Blender's {sum(picked):.1f} px, IoU {iou:.5f}")
sys.exit(0 if union > 50 and iou >= 0.99 else 1)
PY
done
finish
