#!/usr/bin/env bash
# What the passes cost: the default preview at its size and 4 samples per pixel, 48 frames to EXR,
# beauty only beside --aov depth,normal,motion,cryptomatte, each run 3 times (the fastest kept).
# Prints both runs' trace_s and total_s and their ratios (target: passes <= 1.3 x beauty, both in
# tracing time and in wall time, writing included). Usage: bench/aov_benchmark.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
pace=$build/tools/pace
[ -x "$pace" ] || { echo "no $pace: build first (cmake --build $build --target pace)"; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

field() { echo "$1" | grep -o "$2=[0-9.]*" | cut -d= -f2; }
best() {  # label, extra render arguments -> "trace_s total_s" of the fastest of 3 runs
  local label=$1; shift
  local best_trace="" best_total=""
  for _ in 1 2 3; do
    rm -rf "$out/$label"
    local line
    line=$("$pace" render scenes/preview.json --frames 1-48 --samples 4 -o "$out/$label/f.####.exr" --stats --quiet "$@" | tail -n 1)
    local trace total
    trace=$(field "$line" trace_s)
    total=$(field "$line" total_s)
    if [ -z "$best_total" ] || awk -v a="$total" -v b="$best_total" 'BEGIN { exit !(a < b) }'; then
      best_trace=$trace best_total=$total
    fi
  done
  echo "$best_trace $best_total"
}

read -r beauty_trace beauty_total <<< "$(best beauty)"
read -r passes_trace passes_total <<< "$(best passes --aov depth,normal,motion,cryptomatte)"
awk -v bt="$beauty_trace" -v bw="$beauty_total" -v pt="$passes_trace" -v pw="$passes_total" 'BEGIN {
  printf "beauty:  trace_s=%.3f total_s=%.3f\n", bt, bw
  printf "passes:  trace_s=%.3f total_s=%.3f\n", pt, pw
  printf "passes_over_beauty trace=%.3f total=%.3f (target <= 1.3)\n", pt / bt, pw / bw
}'
