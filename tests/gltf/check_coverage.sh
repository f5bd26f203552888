#!/usr/bin/env bash
# pace's alpha against Blender's coverage: check_coverage.sh PACE ASSET FRAMES [OPTION...]
# Renders FRAMES (a comma-separated list of frame numbers) of ASSET at 96×54 with
#   PACE render ASSET -o pace.####.png --width 96 --height 54 --frames FRAMES --samples 64 OPTION...
# and with Blender (tests/blender/coverage_mask.py: Cycles, the asset's camera, alpha = coverage,
# the same OPTIONs: --camera NAME, --animation NAME|INDEX, --fps F), then requires IoU ≥ 0.97
# (MIN_IOU in the environment changes it) of the two alpha masks (threshold 0.5) at every frame
# (tests/tools/iou.py). Exit 0 pass, 1 a frame below it or pace failing, 77 Blender missing.
# BLENDER_ASSET in the environment gives Blender another file to render against pace's ASSET (pace
# export's output of ASSET: tests/export/blender_round_trip.sh).
set -euo pipefail
pace=$1 asset=$2 frames=$3
shift 3
options=("$@")
min_iou=${MIN_IOU:-0.97}
blender_asset=${BLENDER_ASSET:-$asset}
here=$(cd "$(dirname "$0")" && pwd)
width=96 height=54 samples=64
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

start=$SECONDS
if ! "$pace" render "$asset" -o "$tmp/pace.####.png" --width $width --height $height --frames "$frames" \
    --samples $samples --quiet "${options[@]}"; then
  echo "check_coverage: FAIL: pace render $asset failed" >&2
  exit 1
fi
pace_seconds=$((SECONDS - start))
status=0
bash "$here/../blender/blender.sh" --python "$here/../blender/coverage_mask.py" -- "$blender_asset" "$tmp/blender.####.png" \
  --frames "$frames" --width $width --height $height --samples $samples "${options[@]}" >"$tmp/blender.log" 2>&1 ||
  status=$?
if [ $status -eq 77 ]; then
  cat "$tmp/blender.log" >&2
  exit 77
elif [ $status -ne 0 ]; then
  echo "check_coverage: FAIL: Blender's coverage_mask.py exit $status on $blender_asset:" >&2
  tail -20 "$tmp/blender.log" >&2
  exit 1
fi
echo "pace render: ${pace_seconds} s; $(grep '^coverage_mask:' "$tmp/blender.log")"

pairs=()
IFS=',' read -ra list <<<"$frames"
for frame in "${list[@]}"; do
  name=$(printf '%04d' "$frame")
  pairs+=("$tmp/pace.$name.png" "$tmp/blender.$name.png")
done
python3 "$here/../tools/iou.py" "${pairs[@]}" --min "$min_iou" --min-area 50 | sed "s|$tmp/||g"
