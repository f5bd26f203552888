#!/usr/bin/env bash
# The speed a user gets: `pace render` run as a process, exactly as a user runs it, beside the
# bare-Embree ceiling, the in-process tracer and Embree's `viewer --benchmark` on the same mesh,
# camera and resolution (the 80,000-triangle UV sphere of bench_meshes.sh seen from (0, 0, 3),
# 60 degrees, 1280x720, 1 spp, ambient light only: 16% of the rays hit), and the start-up of the
# default preview.
#
# Each round runs, one after the other: `viewer --benchmark 2 10`; primary_rays_benchmark (the
# ceiling, the ceiling through one instance level and pace in-process: 20 timed frames); then
# `pace render SPHERE.json -o out/f.####.exr --stats` and the same to `.png`, 20 frames each,
# as whole processes. For each process it prints Mrays/s as --stats counts them (rays / trace_s)
# and as the wall clock does (rays / the process's whole run, start-up and writing included),
# frames/s of wall time, pace/ceiling, pace/viewer and process/in-process (the gap between what
# the benchmark measures and what a user gets). Then the median of each ratio over the rounds.
# Targets: process pace >= 0.6x the ceiling and >= 2x viewer.
#
# Start-up: process start to first frame written, as `pace render` of one frame of the default
# preview (640x360, 4 spp) to EXR takes as a whole process (an upper bound: the process also exits);
# median of STARTS runs. Target <= 0.2 s.
#
# The machine's other load shows as spread between rounds: quote the medians and the load.
#
#   bench/user_render_benchmark.sh [BUILD_DIR] [ROUNDS]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
rounds=${2:-3}
starts=${STARTS:-5}
frames=20
width=1280
height=720

pace=$build/tools/pace
rays_bin=$build/bench/primary_rays_benchmark
viewer_bin=$(command -v viewer || true)
[ -x "$pace" ] || { echo "no $pace: build target pace first" >&2; exit 2; }
[ -x "$rays_bin" ] || { echo "no $rays_bin: build target primary_rays_benchmark first" >&2; exit 2; }
[ -n "$viewer_bin" ] || { echo "no Embree viewer: apt-get install embree-tools" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shellcheck source=bench/bench_meshes.sh
. bench/bench_meshes.sh
write_uv_sphere "$work/sphere.obj"
cat > "$work/sphere.json" <<JSON
{
  "fps": 24,
  "frames": {"start": 1, "end": $frames},
  "image": {"width": $width, "height": $height, "samples": 1},
  "camera": {"projection": "perspective", "position": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 60},
  "lights": [{"type": "ambient", "intensity": 1}],
  "objects": [{"name": "sphere", "shape": "mesh", "file": "sphere.obj", "color": [0.8, 0.8, 0.8]}]
}
JSON

now() { date +%s.%N; }
field() { grep -o "$2=[0-9.]*" <<< "$1" | head -n 1 | cut -d= -f2; }
median() { sort -g | awk '{ v[NR] = $1 } END { printf "%.3f", NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f\n", (b > 0 ? a / b : 0) }'; }

# Runs `pace render` on the sphere to extension $1; sets stats_mrays, wall_mrays, wall_s, fps.
run_pace() {
  rm -rf "$work/out"
  local start end line
  start=$(now)
  line=$("$pace" render "$work/sphere.json" -o "$work/out/f.####.$1" --stats --quiet | tail -n 1)
  end=$(now)
  wall_s=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }')
  stats_mrays=$(field "$line" mrays_per_s)
  wall_mrays=$(awk -v r="$(field "$line" rays)" -v s="$wall_s" 'BEGIN { printf "%.2f", r / s / 1e6 }')
  fps=$(awk -v s="$wall_s" -v n="$frames" 'BEGIN { printf "%.1f", n / s }')
  stats_line=$line
}

echo "sphere: 80,000 triangles, ${width}x${height}, 1 spp, ambient, $frames frames; load: $(cut -d' ' -f1-3 /proc/loadavg)"
for ((round = 1; round <= rounds; ++round)); do
  viewer=$("$viewer_bin" -i "$work/sphere.obj" --size $width $height --vp 0 0 3 --vi 0 0 0 --vu 0 1 0 --fov 60 \
    --benchmark 2 10 2>&1 | awk '/BENCHMARK_RENDER_MRAYPS_AVG /{print $2}')
  "$rays_bin" --obj "$work/sphere.obj" --size $width $height --vp 0 0 3 --vi 0 0 0 --vu 0 1 0 --fov 60 \
    --skip 2 --frames $frames > "$work/rays.txt" 2>/dev/null
  ceiling=$(awk '/^CEILING_MRAYS_PER_S_AVG/{print $2}' "$work/rays.txt")
  in_process=$(awk '/^PACE_MRAYS_PER_S_AVG/{print $2}' "$work/rays.txt")
  echo "round $round: viewer $viewer, ceiling $ceiling, pace in-process $in_process Mrays/s" \
    "(in-process pace/ceiling $(awk '/^PACE_OVER_CEILING/{print $2}' "$work/rays.txt"))"
  ratio "$in_process" "$ceiling" >> "$work/in_process_over_ceiling"
  for extension in exr png; do
    run_pace $extension
    echo "  pace render -o f.####.$extension: $stats_line"
    echo "    --stats $stats_mrays Mrays/s, wall $wall_mrays Mrays/s, ${wall_s} s, $fps frames/s;" \
      "pace/ceiling $(ratio "$stats_mrays" "$ceiling") (wall $(ratio "$wall_mrays" "$ceiling")), " \
      "pace/viewer $(ratio "$stats_mrays" "$viewer") (wall $(ratio "$wall_mrays" "$viewer")), " \
      "process/in-process $(ratio "$stats_mrays" "$in_process")"
    ratio "$stats_mrays" "$ceiling" >> "$work/$extension.ceiling"
    ratio "$wall_mrays" "$ceiling" >> "$work/$extension.wall_ceiling"
    ratio "$stats_mrays" "$viewer" >> "$work/$extension.viewer"
    ratio "$wall_mrays" "$viewer" >> "$work/$extension.wall_viewer"
    ratio "$stats_mrays" "$in_process" >> "$work/$extension.in_process"
    echo "$fps" >> "$work/$extension.fps"
  done
done

echo "medians over $rounds rounds (in-process pace/ceiling $(median < "$work/in_process_over_ceiling")):"
for extension in exr png; do
  echo "  $extension: pace/ceiling $(median < "$work/$extension.ceiling") (wall $(median < "$work/$extension.wall_ceiling");" \
    "target >= 0.6), pace/viewer $(median < "$work/$extension.viewer") (wall $(median < "$work/$extension.wall_viewer");" \
    "target >= 2), process/in-process $(median < "$work/$extension.in_process"), $(median < "$work/$extension.fps") frames/s"
done

for ((run = 1; run <= starts; ++run)); do
  rm -rf "$work/first"
  start=$(now)
  "$pace" render scenes/preview.json --frames 1 -o "$work/first/f.####.exr" --quiet
  end=$(now)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.4f\n", b - a }' >> "$work/starts"
done
echo "start-up: process start to first preview frame written (640x360, 4 spp, EXR):" \
  "$(median < "$work/starts") s median of $starts (target <= 0.2 s); load: $(cut -d' ' -f1-3 /proc/loadavg)"
