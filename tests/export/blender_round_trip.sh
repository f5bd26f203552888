#!/usr/bin/env bash
# Export round trip: `pace export` writes scenes/crane.json (a three-level hierarchy with pivots,
# a camera moving on a path while looking at a moving point); Blender 3.4 imports the .glb with its
# own glTF importer and renders coverage masks through the file's camera with Cycles; each must
# match pace's own coverage of the frame with IoU ≥ 0.97.
#   blender_round_trip.sh PACE SOURCE_DIR      (exit 77: Blender is not installed, skipped)
# Blender's masks and the IoU come from the shared tools (tests/blender/coverage_mask.py,
# tests/tools/iou.py) when the tree has them, else from tests/export/blender_coverage.py, which
# does both in one Blender run. pace's coverage is its render's alpha when it writes one, else the
# scene re-lit as white objects under a white ambient light of 1 on black, whose linear red is the
# fraction of each pixel's samples that hit geometry.
set -euo pipefail
pace=$1
source_dir=$2
command -v blender >/dev/null 2>&1 || { echo "blender not installed: skipped"; exit 77; }
source "$source_dir/tests/cli/cli_test_lib.sh"
scene=$source_dir/scenes/crane.json
width=240 height=135 frames=1,24,48 samples=32 min_iou=0.97
shared_masks=$source_dir/tests/blender/coverage_mask.py
shared_iou=$source_dir/tests/tools/iou.py

check "export crane.glb" "$pace" export "$scene" -o "$work/crane.glb" --quiet

# pace's masks: pace.####.png with coverage in alpha.
"$pace" render "$scene" --frames "$frames" --width $width --height $height --samples 16 -o "$work/pace.####.png" --quiet
if ! oiiotool --info -v "$work/pace.0001.png" | grep -q "channel list: R, G, B, A"; then
  node -e '
    const fs = require("fs");
    const scene = JSON.parse(fs.readFileSync(process.argv[1], "utf8"));
    scene.background = [0, 0, 0];
    scene.lights = [{type: "ambient", color: [1, 1, 1], intensity: 1}];
    for (const object of scene.objects) object.color = [1, 1, 1];
    fs.writeFileSync(process.argv[2], JSON.stringify(scene));
  ' "$scene" "$work/coverage.json"
  check "pace renders coverage" "$pace" render "$work/coverage.json" --frames "$frames" --width $width \
    --height $height --samples 16 -o "$work/coverage.####.exr" --quiet
  for frame in ${frames//,/ }; do
    f=$(printf %04d "$frame")
    oiiotool "$work/coverage.$f.exr" --ch "R,G,B,A=R" -d uint16 -o "$work/pace.$f.png"
  done
fi

if [ -f "$shared_masks" ] && [ -f "$shared_iou" ]; then
  check "Blender renders masks" blender -b --factory-startup --python-exit-code 1 --python "$shared_masks" -- \
    "$work/crane.glb" "$work/blender.####.png" --frames "$frames" --width $width --height $height --samples $samples
  pairs=()
  for frame in ${frames//,/ }; do
    f=$(printf %04d "$frame")
    pairs+=("$work/pace.$f.png" "$work/blender.$f.png")
  done
  check "Blender's masks match pace's (IoU >= $min_iou)" python3 "$shared_iou" "${pairs[@]}" --min $min_iou
else
  check "Blender's masks match pace's (IoU >= $min_iou)" blender -b --factory-startup --python-exit-code 2 \
    --python "$source_dir/tests/export/blender_coverage.py" -- --asset "$work/crane.glb" --fps 24 \
    --width $width --height $height --samples $samples --frames "$frames" --out "$work" \
    --pace "$work/pace.####.png" --min-iou $min_iou
fi
finish
