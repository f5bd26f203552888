#!/usr/bin/env bash
# Sequence throughput of `pace render`: 240 frames of the default scene at 640x360, 1 sample, PNG.
# Prints frames/s, wall time, trace_s and total_s (target: total_s <= 1.3 x trace_s, i.e. encoding
# overlaps rendering and nothing is rebuilt per frame), and peak memory for 60 and 240 frames
# (target: flat with sequence length). Usage: bench/sequence_benchmark.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
pace=$build/tools/pace
[ -x "$pace" ] || { echo "no $pace: build first (cmake --build $build --target pace)"; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

run() {  # frames -> prints the stats line and peak RSS in KiB
  local frames=$1
  rm -rf "$out/seq"
  /usr/bin/time -f "peak_rss_kib=%M" "$pace" render scenes/preview.json --frames "1-$frames" --width 640 --height 360 \
    --samples 1 -o "$out/seq/f.####.png" --stats --quiet 2>"$out/time.txt" | tail -n 1
  grep -o 'peak_rss_kib=[0-9]*' "$out/time.txt"
}

short=$(run 60)
long=$(run 240)
echo "60 frames:  $short" | tr '\n' ' '; echo
echo "240 frames: $long" | tr '\n' ' '; echo

field() { echo "$1" | grep -o "$2=[0-9.]*" | cut -d= -f2; }
trace=$(field "$long" trace_s)
total=$(field "$long" total_s)
rss_short=$(field "$short" peak_rss_kib)
rss_long=$(field "$long" peak_rss_kib)
awk -v trace="$trace" -v total="$total" -v a="$rss_short" -v b="$rss_long" 'BEGIN {
  printf "frames_per_s=%.1f wall_s=%.2f total_over_trace=%.3f (target <= 1.3)\n", 240 / total, total, total / trace
  printf "peak_rss 60 frames=%.1f MiB, 240 frames=%.1f MiB, ratio=%.3f (target: flat, ~1)\n", a / 1024, b / 1024, b / a
}'
