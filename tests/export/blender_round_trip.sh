#!/usr/bin/env bash
# Export round trip: `pace export` writes scenes/crane.json (a three-level hierarchy with pivots,
# a camera moving on a path while looking at a moving point); Blender 3.4 imports the .glb with its
# own glTF importer and renders coverage masks through the file's camera with Cycles; each must
# match pace's own coverage of the frame with IoU ≥ 0.97. Then the exports of two assets, a skinned
# limb (skin.glb) and morph targets (morph.gltf), and of a scene placing a skinned asset twice
# (two_limbs.json): Blender's coverage of the exported file against pace's render of the asset or
# scene itself (tests/gltf/check_coverage.sh), IoU ≥ 0.97 — a skin lost or baked still would fail
# it (measured 0.15 with the skin removed).
#   blender_round_trip.sh PACE SOURCE_DIR      (exit 77: Blender is not installed, skipped)
# Blender's masks and the IoU come from the shared tools (tests/blender/coverage_mask.py through
# tests/blender/blender.sh, tests/tools/iou.py); pace's coverage is its render's alpha.
set -euo pipefail
pace=$1
source_dir=$2
command -v blender >/dev/null 2>&1 || { echo "blender not installed: skipped"; exit 77; }
source "$source_dir/tests/cli/cli_test_lib.sh"
scene=$source_dir/scenes/crane.json
width=240 height=135 frames=1,24,48 samples=32 min_iou=0.97

check "export crane.glb" "$pace" export "$scene" -o "$work/crane.glb" --quiet

# pace's masks: the alpha of its own render (the fraction of each pixel's samples that hit geometry).
check "pace renders the frames" "$pace" render "$scene" --frames "$frames" --width $width --height $height \
  --samples 16 -o "$work/pace.####.png" --quiet

check "Blender renders masks" bash "$source_dir/tests/blender/blender.sh" --python \
  "$source_dir/tests/blender/coverage_mask.py" -- "$work/crane.glb" "$work/blender.####.png" --frames "$frames" \
  --width $width --height $height --samples $samples
pairs=()
for frame in ${frames//,/ }; do
  f=$(printf %04d "$frame")
  pairs+=("$work/pace.$f.png" "$work/blender.$f.png")
done
check "Blender's masks match pace's (IoU >= $min_iou)" python3 "$source_dir/tests/tools/iou.py" "${pairs[@]}" \
  --min $min_iou

for case in tests/gltf/assets/skin.glb:4,10,15,21 tests/gltf/assets/morph.gltf:3,9,15,20 \
  tests/export/scenes/two_limbs.json:0,8,16,24; do
  asset=$source_dir/${case%%:*}
  name=$(basename "${asset%.*}")
  check "export $name" "$pace" export "$asset" -o "$work/$name.glb" --quiet
  check "Blender plays the export of $name as pace renders $name (IoU >= 0.97)" \
    env BLENDER_ASSET="$work/$name.glb" bash "$source_dir/tests/gltf/check_coverage.sh" "$pace" "$asset" "${case##*:}"
done
finish
