#!/usr/bin/env bash
# The preview scene with its lights (shadow rays) at 640x360, 1 and 4 samples per pixel: Mrays/s,
# frames/s, and the share of trace time spent inside Embree calls (target: >= 60%), measured by
# sampling the process with perf (linux-perf) only while the benchmark traces: the share is the
# samples in libembree3 over all the process's samples in that window (pace's own code, TBB,
# libc/libm and the kernel are the rest, and are listed).
#
#   bench/preview_benchmark.sh [BUILD_DIR] [ROUNDS]
#
# Without a usable perf the figures are printed and the share is reported as not measured.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
rounds=${2:-3}
bin=$build/bench/frame_benchmark
[ -x "$bin" ] || { echo "no $bin: build target frame_benchmark first" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

perf_ok=0
if command -v perf >/dev/null 2>&1 && perf record -e cpu-clock -o "$work/probe.data" true >/dev/null 2>&1; then
  perf_ok=1
fi

for spp in 1 4; do
  for round in $(seq 1 "$rounds"); do
    filter="preview/spp/$spp/"
    if [ "$perf_ok" = 1 ]; then
      rm -f "$work/ctl" "$work/ack" && mkfifo "$work/ctl" "$work/ack"
      perf record -e cpu-clock -F 2000 -D -1 --control "fifo:$work/ctl,$work/ack" -o "$work/trace.data" -- \
        "$bin" --frames 48 --perf-control "$work/ctl" "$work/ack" --benchmark_filter="$filter" \
        > "$work/out.txt" 2> "$work/perf.log"
      perf report -i "$work/trace.data" --sort dso --stdio 2> /dev/null |
        awk '/^ *[0-9.]+%/ { gsub("%", "", $1); share[$2] += $1 }
             END { embree = 0; rest = "";
                   for (d in share) { if (d ~ /libembree/) embree += share[d]; else if (share[d] >= 1) rest = rest sprintf(" %s %.1f%%", d, share[d]) }
                   printf "embree_share=%.1f%% (others:%s)", embree, rest }' > "$work/share.txt"
    else
      "$bin" --frames 48 --benchmark_filter="$filter" > "$work/out.txt" 2> /dev/null
      echo "embree_share=not measured (perf unavailable)" > "$work/share.txt"
    fi
    counters=$(grep -o 'Mrays/s=[0-9.]*\|frames/s=[0-9.]*\|trace_ms=[0-9.]*' "$work/out.txt" | tr '\n' ' ')
    echo "spp=$spp round $round: ${counters}$(cat "$work/share.txt")"
  done
done
echo "target: embree_share >= 60% at both sample counts"
