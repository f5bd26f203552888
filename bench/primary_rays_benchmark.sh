#!/bin/sh
# Primary rays: pace's Renderer beside the bare-Embree ceiling on the same rays (in one process,
# frame by frame: bench/embree_ceiling.h) and beside Embree's own `viewer --benchmark`, on two
# meshes at 1280x720, one sample per pixel, ambient light only:
#   sphere   an 80,000-triangle UV sphere (radius 1) seen from (0, 0, 3) with a 60-degree field of
#            view: 16% of the rays hit;
#   terrain  a bumpy height field (GRID x GRID quads) that every ray hits.
# Both meshes are generated here, in a temporary directory. Each round runs `viewer --benchmark 2 10`
# and then `primary_rays_benchmark` (2 warm-up rounds, FRAMES timed rounds of pace, ceiling and
# instanced ceiling in rotating order) with the same camera options, and prints the figures; the
# summary gives each ratio's range over the rounds. Targets: pace >= 0.6x the ceiling and >= 2x
# viewer, on both meshes. Everything uses every core: the machine's other load shows as spread.
#
#   bench/primary_rays_benchmark.sh [BUILD_DIR] [ROUNDS]
set -eu

build_dir=${1:-build}
rounds=${2:-3}
grid=${GRID:-400}
frames=${FRAMES:-20}
width=1280
height=720

pace_bin="$build_dir/bench/primary_rays_benchmark"
viewer_bin=$(command -v viewer || true)
[ -x "$pace_bin" ] || { echo "no $pace_bin: build target primary_rays_benchmark first" >&2; exit 2; }
[ -n "$viewer_bin" ] || { echo "no Embree viewer: apt-get install embree-tools" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# UV sphere of radius 1: 200 slices x 201 stacks, triangle fans at the poles, quads between:
# 2 * 200 + 2 * 200 * 199 = 80,000 triangles, with normals.
awk -v slices=200 -v stacks=201 'BEGIN {
  pi = 3.14159265358979
  print "v 0 1 0"; print "vn 0 1 0"
  for (j = 1; j < stacks; j++) { th = pi * j / stacks
    for (i = 0; i < slices; i++) { ph = 2 * pi * i / slices
      x = sin(th) * cos(ph); y = cos(th); z = sin(th) * sin(ph)
      printf "v %.6f %.6f %.6f\nvn %.6f %.6f %.6f\n", x, y, z, x, y, z } }
  print "v 0 -1 0"; print "vn 0 -1 0"
  bottom = 2 + (stacks - 1) * slices
  for (i = 0; i < slices; i++) { a = 2 + i; b = 2 + (i + 1) % slices; printf "f 1//1 %d//%d %d//%d\n", b, b, a, a }
  for (j = 0; j < stacks - 2; j++) for (i = 0; i < slices; i++) {
    a = 2 + j * slices + i; b = 2 + j * slices + (i + 1) % slices; c = a + slices; d = b + slices
    printf "f %d//%d %d//%d %d//%d\nf %d//%d %d//%d %d//%d\n", a, a, b, b, c, c, b, b, d, d, c, c }
  for (i = 0; i < slices; i++) { a = 2 + (stacks - 2) * slices + i; b = 2 + (stacks - 2) * slices + (i + 1) % slices
    printf "f %d//%d %d//%d %d//%d\n", bottom, bottom, a, a, b, b }
}' > "$work/sphere.obj"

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
}' > "$work/terrain.obj"

range() {  # min and max of the numbers on stdin
  sort -g | awk 'NR == 1 { lo = $1 } { hi = $1 } END { printf "%.3f-%.3f", lo, hi }'
}

for mesh in sphere terrain; do
  case $mesh in
    sphere) camera="--vp 0 0 3 --vi 0 0 0 --vu 0 1 0 --fov 60" ;;
    terrain) camera="--vp 0 2.2 2.6 --vi 0 0 0.2 --vu 0 1 0 --fov 45" ;;
  esac
  echo "$mesh: $(grep -c '^f' "$work/$mesh.obj") triangles, ${width}x${height}, camera: $camera"
  : > "$work/ceiling_ratios" && : > "$work/viewer_ratios"
  round=1
  while [ "$round" -le "$rounds" ]; do
    # shellcheck disable=SC2086  # the camera options are meant to split into words
    v=$("$viewer_bin" -i "$work/$mesh.obj" --size $width $height $camera --benchmark 2 10 2>&1 |
        awk '/BENCHMARK_RENDER_MRAYPS_AVG /{print $2}')
    # shellcheck disable=SC2086
    "$pace_bin" --obj "$work/$mesh.obj" --size $width $height $camera --skip 2 --frames "$frames" \
      > "$work/pace.txt" 2>/dev/null
    p=$(awk '/PACE_MRAYS_PER_S_AVG/{print $2}' "$work/pace.txt")
    c=$(awk '/^CEILING_MRAYS_PER_S_AVG/{print $2}' "$work/pace.txt")
    ic=$(awk '/INSTANCED_CEILING_MRAYS_PER_S_AVG/{print $2}' "$work/pace.txt")
    pc=$(awk '/^PACE_OVER_CEILING/{print $2}' "$work/pace.txt")
    pic=$(awk '/PACE_OVER_INSTANCED_CEILING/{print $2}' "$work/pace.txt")
    pv=$(awk -v p="$p" -v v="$v" 'BEGIN{printf "%.3f", p / v}')
    echo "  round $round: viewer $v, pace $p, ceiling $c, ceiling through an instance $ic Mrays/s;" \
         "pace/ceiling $pc, pace/instanced ceiling $pic, pace/viewer $pv"
    echo "$pc" >> "$work/ceiling_ratios"
    echo "$pv" >> "$work/viewer_ratios"
    round=$((round + 1))
  done
  echo "  $mesh: pace/ceiling $(range < "$work/ceiling_ratios") (target >= 0.6)," \
       "pace/viewer $(range < "$work/viewer_ratios") (target >= 2)"
done
