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

# shellcheck source=bench/bench_meshes.sh
. "$(dirname "$0")/bench_meshes.sh"
write_uv_sphere "$work/sphere.obj"
write_terrain "$work/terrain.obj" "$grid"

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
