#!/usr/bin/env bash
# Export round trip: `pace export` writes scenes/crane.json (a three-level hierarchy with pivots,
# a camera moving on a path while looking at a moving point); Blender 3.4 imports the .glb with its
# own glTF importer and renders coverage masks through the file's camera with Cycles; each must
# match pace's own coverage of the frame with IoU ≥ 0.97.
#   blender_round_trip.sh PACE SOURCE_DIR      (exit 77: Blender is not installed, skipped)
# Blender's masks and the IoU come from the shared tools (tests/blender/coverage_mask.py,
# tests/tools/iou.py) when the tree has them, else from tests/export/blender_coverage.py, which
# does both in one Blender run; pace's coverage is its render's alpha.
set -euo pipefail
pace=$1
source_dir=$2
command -v blender >/dev/null 2>&1 || { echo "blender not installed: skipped"; exit 77; }
# Blender's Python takes its prefix from the first python3.11 on PATH: keep Debian's (and its numpy).
blender() { PATH=/usr/sbin:/usr/bin:/sbin:/bin command blender "$@"; }
source "$source_dir/tests/cli/cli_test_lib.sh"
scene=$source_dir/scenes/crane.json
width=240 height=135 frames=1,24,48 samples=32 min_iou=0.97
shared_masks=$source_dir/tests/blender/coverage_mask.py
shared_iou=$source_dir/tests/tools/iou.py

check "export crane.glb" "$pace" export "$scene" -o "$work/crane.glb" --quiet

# pace's masks: the alpha of its own render (the fraction of each pixel's samples that hit geometry).
check "pace renders the frames" "$pace" render "$scene" --frames "$frames" --width $width --height $height \
  --samples 16 -o "$work/pace.####.png" --quiet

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
