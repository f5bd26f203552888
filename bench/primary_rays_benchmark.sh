#!/bin/sh
# Primary-ray throughput: pace's Renderer against Embree's own viewer, same mesh, camera, size.
#
#   bench/primary_rays_benchmark.sh [BUILD_DIR] [ROUNDS]
#
# Generates a bumpy terrain OBJ (GRID x GRID quads as triangles, in a temporary directory),
# then for each round runs `viewer --benchmark 2 10` and `primary_rays_benchmark` (2 warm-up
# frames, 10 timed) with identical camera options, and prints each Mrays/s, the best of each,
# and the ratio pace/viewer (target >= 1). Both use every core; run on an otherwise idle machine.
set -eu

build_dir=${1:-build}
rounds=${2:-3}
grid=${GRID:-400}
width=1280
height=720
camera="--vp 0 2.2 2.6 --vi 0 0 0.2 --vu 0 1 0 --fov 45"

pace_bin="$build_dir/bench/primary_rays_benchmark"
viewer_bin=$(command -v viewer || true)
[ -x "$pace_bin" ] || { echo "no $pace_bin: build target primary_rays_benchmark first" >&2; exit 2; }
[ -n "$viewer_bin" ] || { echo "no Embree viewer: apt-get install embree-tools" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mesh="$work/terrain.obj"

# Height field y = 0.15 sin(5x) cos(4z) + 0.05 sin(17x + 9z) over [-2, 2]^2, with normals.
awk -v n="$grid" 'BEGIN {
  for (j = 0; j <= n; j++) for (i = 0; i <= n; i++) {
    x = -2 + 4 * i / n; z = -2 + 4 * j / n
    y = 0.15 * sin(5 * x) * cos(4 * z) + 0.05 * sin(17 * x + 9 * z)
    dx = 0.75 * cos(5 * x) * cos(4 * z) + 0.85 * cos(17 * x + 9 * z)
    dz = -0.6 * sin(5 * x) * sin(4 * z) + 0.45 * cos(17 * x + 9 * z)
    printf "v %.6f %.6f %.6f\n", x, y, z
    l = sqrt(dx * dx + 1 + dz * dz); printf "vn %.6f %.6f %.6f\n", -dx / l, 1 / l, -dz / l
  }
  for (j = 0; j < n; j++) for (i = 0; i < n; i++) {
    a = j * (n + 1) + i + 1; b = a + 1; c = a + n + 1; d = c + 1
    printf "f %d//%d %d//%d %d//%d\nf %d//%d %d//%d %d//%d\n", a, a, c, c, b, b, b, b, c, c, d, d
  }
}' > "$mesh"
echo "mesh: $mesh, $((2 * grid * grid)) triangles; ${width}x${height}; camera: $camera"

best_viewer=0
best_pace=0
round=1
while [ "$round" -le "$rounds" ]; do
  # shellcheck disable=SC2086  # the camera options are meant to split into words
  v=$("$viewer_bin" -i "$mesh" --size $width $height $camera --benchmark 2 10 2>&1 |
      awk '/BENCHMARK_RENDER_MRAYPS_AVG /{print $2}')
  # shellcheck disable=SC2086
  p=$("$pace_bin" --obj "$mesh" --size $width $height $camera --skip 2 --frames 10 2>/dev/null |
      awk '/PACE_MRAYS_PER_S_AVG/{print $2}')
  echo "round $round: viewer $v Mrays/s, pace $p Mrays/s"
  best_viewer=$(awk -v a="$best_viewer" -v b="$v" 'BEGIN{print (b > a) ? b : a}')
  best_pace=$(awk -v a="$best_pace" -v b="$p" 'BEGIN{print (b > a) ? b : a}')
  round=$((round + 1))
done
echo "best: viewer $best_viewer Mrays/s, pace $best_pace Mrays/s"
awk -v p="$best_pace" -v v="$best_viewer" 'BEGIN{printf "ratio pace/viewer: %.3f (target >= 1)\n", p / v}'
