#!/usr/bin/env bash
# Renders the golden frames of one scene (first, middle and last frame, 160x90, PNG and EXR) and
# compares each with tests/golden/ through `pace compare`, with the thresholds OpenImageIO's own
# test suite uses. Usage: check_golden.sh PACE_BINARY SCENE_FILE
# After an intended change, re-bless with: bash tools/bless_golden.sh build/tools/pace
set -euo pipefail
pace=$1
scene=$2
golden=$(cd "$(dirname "$0")" && pwd)
name=$(basename "$scene" .json)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

shopt -s nullglob
blessed=("$golden/$name".*.png "$golden/$name".*.exr)
if [ ${#blessed[@]} -eq 0 ]; then
  echo "FAIL $name: no golden frames in tests/golden/ (run: bash tools/bless_golden.sh build/tools/pace)"
  echo "0 passed, 1 failed"
  exit 1
fi

passed=0
failed=0
for file in "${blessed[@]}"; do
  base=$(basename "$file")           # <scene>.<frame>.<ext>
  extension=${base##*.}
  frame=${base%.*}; frame=${frame##*.}
  "$pace" render "$scene" --width 160 --height 90 --frames "$((10#$frame))" -o "$work/$name.####.$extension" --quiet
  if "$pace" compare "$work/$base" "$file" --fail 0.004 --failpercent 0.02 --hardfail 0.012 > "$work/compare.txt"; then
    passed=$((passed + 1)); echo "ok   $base"
  else
    failed=$((failed + 1)); echo "FAIL $base"; sed 's/^/    /' "$work/compare.txt"
  fi
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
