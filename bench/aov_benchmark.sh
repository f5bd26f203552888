#!/usr/bin/env bash
# What the passes cost as `pace render` runs them: the default preview at its size and 4 samples per
# pixel, 48 frames to EXR, beauty only beside each pass alone (--aov depth, normal, motion,
# cryptomatte) and all four, 3 rounds with every configuration once per round (so the machine's
# load falls on all alike), the fastest run of each kept. Prints each one's trace_s and total_s and
# their ratios to beauty's (target: each pass <= 1.3 x beauty, both in tracing time and in wall
# time, writing included); beside them cpu_s, the process's user + system seconds (the least of the
# rounds), which the other work on a shared machine moves least. bench/aov_frame_benchmark measures
# the tracer's share alone, in memory.
# Usage: bench/aov_benchmark.sh [build-dir] [rounds]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
rounds=${2:-3}
pace=$build/tools/pace
[ -x "$pace" ] || { echo "no $pace: build first (cmake --build $build --target pace)"; exit 2; }
[ -x /usr/bin/time ] || { echo "no /usr/bin/time (Debian's time package)"; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

labels=(beauty depth normal motion cryptomatte all)
passes=("" depth normal motion cryptomatte depth,normal,motion,cryptomatte)
declare -A best_trace best_total best_cpu

field() { echo "$1" | grep -o "$2=[0-9.]*" | cut -d= -f2; }
for _ in $(seq "$rounds"); do
  for i in "${!labels[@]}"; do
    label=${labels[$i]}
    rm -rf "${out:?}/$label"
    aov=()
    [ -n "${passes[$i]}" ] && aov=(--aov "${passes[$i]}")
    line=$(/usr/bin/time -f "%U %S" -o "$out/cpu" "$pace" render scenes/preview.json --frames 1-48 --samples 4 \
      -o "$out/$label/f.####.exr" --stats --quiet "${aov[@]}" | tail -n 1)
    trace=$(field "$line" trace_s)
    total=$(field "$line" total_s)
    cpu=$(awk '{ print $1 + $2 }' "$out/cpu")
    if [ -z "${best_cpu[$label]:-}" ] || awk -v a="$cpu" -v b="${best_cpu[$label]}" 'BEGIN { exit !(a < b) }'; then
      best_cpu[$label]=$cpu
    fi
    if [ -z "${best_total[$label]:-}" ] || awk -v a="$total" -v b="${best_total[$label]}" 'BEGIN { exit !(a < b) }'; then
      best_trace[$label]=$trace best_total[$label]=$total
    fi
  done
done
for label in "${labels[@]}"; do
  awk -v label="$label" -v t="${best_trace[$label]}" -v w="${best_total[$label]}" -v c="${best_cpu[$label]}" \
    -v bt="${best_trace[beauty]}" -v bw="${best_total[beauty]}" -v bc="${best_cpu[beauty]}" 'BEGIN {
    printf "%-12s trace_s=%.3f total_s=%.3f cpu_s=%.2f over_beauty trace=%.3f total=%.3f cpu=%.3f (target <= 1.3)\n",
      label ":", t, w, c, t / bt, w / bw, c / bc
  }'
done
