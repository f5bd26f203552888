#!/usr/bin/env bash
# Renders the golden frames of one scene (first, middle and last frame of its range, 160x90, PNG
# and EXR: golden_frames.sh) and compares them with tests/golden/ through `pace compare`, with the
# thresholds OpenImageIO's own test suite uses. Fails when one of the six files is missing, when
# tests/golden/ holds other frames of the scene (its range changed), or when a frame differs.
# Usage: check_golden.sh PACE_BINARY SCENE_FILE
#        check_golden.sh --orphans SCENES_DIR   (fails on golden files of no scene in SCENES_DIR)
# After an intended change, re-bless with: bash scripts/bless_golden.sh build/tools/pace
set -euo pipefail
golden=$(cd "$(dirname "$0")" && pwd)
source "$golden/golden_frames.sh"
rebless="re-bless with: bash scripts/bless_golden.sh build/tools/pace"

if [ "${1:-}" = --orphans ]; then
  scenes=$2
  orphans=()
  for file in "$golden"/*.png "$golden"/*.exr; do
    base=$(basename "$file")
    [ -f "$scenes/${base%%.*}.json" ] || orphans+=("$base")
  done
  if [ ${#orphans[@]} -gt 0 ]; then
    echo "FAIL golden frames of no scene in $scenes: ${orphans[*]} (delete them, or $rebless)"
    exit 1
  fi
  echo "ok   every golden frame belongs to a scene"
  exit 0
fi

pace=$1
scene=$2
name=$(basename "$scene" .json)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

read -r first middle last <<< "$(golden_frames "$scene")"
frames="$first,$middle,$last"
problems=0
for extension in png exr; do
  expected=()
  for frame in $first $middle $last; do expected+=("$(golden_file "$name" "$frame" "$extension")"); done
  for file in "${expected[@]}"; do
    [ -f "$golden/$file" ] || { echo "FAIL $file is missing ($rebless)"; problems=$((problems + 1)); }
  done
  # Any other frame of this scene means the range moved since the frames were blessed.
  for file in "$golden/$name".*."$extension"; do
    [ -e "$file" ] || continue
    base=$(basename "$file")
    [[ "$base" =~ ^"$name"\.-?[0-9]+\."$extension"$ ]] || continue
    [[ " ${expected[*]} " == *" $base "* ]] ||
      { echo "FAIL $base is not a golden frame of $name's range $first-$last ($rebless)"; problems=$((problems + 1)); }
  done
done
[ "$problems" -eq 0 ] || { echo "$problems problems with $name's golden frames"; exit 1; }

failed=0
for extension in png exr; do
  "$pace" render "$scene" --width 160 --height 90 --frames "$frames" -o "$work/$name.####.$extension" --quiet
  if "$pace" compare "$work/$name.####.$extension" "$golden/$name.####.$extension" --frames "$frames" \
      --fail 0.004 --failpercent 0.02 --hardfail 0.012 > "$work/compare.txt"; then
    echo "ok   $name frames $frames ($extension)"
  else
    failed=$((failed + 1))
    echo "FAIL $name frames $frames ($extension)"
    sed 's/^/    /' "$work/compare.txt"
  fi
done
[ "$failed" -eq 0 ]
