#!/usr/bin/env bash
# pace beside Blender's Cycles on the same skinned glTF asset (tests/gltf/assets/skin.glb: a limb
# skinned on three joints, its camera and a point light), 24 frames (0-23) at 640x360, 1 sample,
# to PNG, each as a whole process (start-up, import, rendering and writing the files), the two
# alternating in each round: `pace render ASSET` against Blender 3.4 from Debian running
# bench/blender_render.py. Prints both wall times and blender/pace per round, then the median
# ratio. Target: pace >= 15x faster. Without Blender it says so and exits 0 (nothing to measure).
#
#   bench/blender_benchmark.sh [BUILD_DIR] [ROUNDS]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
rounds=${2:-3}
asset=tests/gltf/assets/skin.glb
pace=$build/tools/pace
[ -x "$pace" ] || { echo "no $pace: build target pace first" >&2; exit 2; }
if ! command -v blender > /dev/null 2>&1; then
  echo "blender_benchmark: SKIP: no blender on PATH (scripts/setup.sh --test installs Debian's)"
  exit 0
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

now() { date +%s.%N; }
seconds() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b - a }'; }
median() { sort -g | awk '{ v[NR] = $1 } END { printf "%.2f", NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

echo "$asset, frames 0-23, 640x360, 1 spp, PNG; $(blender --version 2> /dev/null | head -n 1);" \
  "load: $(cut -d' ' -f1-3 /proc/loadavg)"
for ((round = 1; round <= rounds; ++round)); do
  rm -rf "$work/pace" "$work/blender"
  start=$(now)
  "$pace" render "$asset" --frames 0-23 --width 640 --height 360 --samples 1 -o "$work/pace/f.####.png" --quiet
  pace_s=$(seconds "$start" "$(now)")
  start=$(now)
  # Debian's system PATH, so that Blender's Python is its own (tests/blender/blender.sh says why).
  PATH=/usr/sbin:/usr/bin:/sbin:/bin blender -b --factory-startup --python-exit-code 1 \
    --python bench/blender_render.py -- "$PWD/$asset" 0 23 640 360 "$work/blender/f." > "$work/blender.log" 2>&1 ||
    { cat "$work/blender.log" >&2; exit 1; }
  blender_s=$(seconds "$start" "$(now)")
  written=$(find "$work/blender" -name 'f.*.png' | wc -l)
  [ "$written" -eq 24 ] || { echo "Blender wrote $written frames, not 24" >&2; exit 1; }
  ratio=$(awk -v p="$pace_s" -v b="$blender_s" 'BEGIN { printf "%.2f", b / p }')
  echo "round $round: pace ${pace_s} s, Blender Cycles ${blender_s} s: blender/pace ${ratio}x"
  echo "$ratio" >> "$work/ratios"
done
echo "blender/pace median $(median < "$work/ratios")x over $rounds rounds (target >= 15); load: $(cut -d' ' -f1-3 /proc/loadavg)"
