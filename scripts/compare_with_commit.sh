#!/usr/bin/env bash
# compare_with_commit.sh OLD_COMMIT [NEW_PACE]: are this tree's frames the frames OLD_COMMIT renders?
# Builds OLD_COMMIT's `pace` (Release, ccache when installed) in a temporary detached worktree, then
# renders every scenes/*.json and every tests/gltf/assets file of this tree with both binaries — a
# few frames each, as EXR and as PNG, with default settings and with --threads 1 — and compares each
# pair: EXR pixels with `idiff -fail 0 -failpercent 0 -warn 0` (OpenImageIO stamps DateTime into EXR
# headers, so the files themselves always differ); PNG files byte for byte (cmp), else their straight
# 8-bit codes with `oiiotool --diff` (a commit before the deflate engine's change, a48b6ef, wrote
# another IDAT stream of the same rows; docs/images.md).
# NEW_PACE defaults to build/tools/pace (built here when missing). Prints one line per input and
# variant, then the counts; exits 1 on any difference or on a render only the new binary fails,
# 0 otherwise. An input the old commit cannot render (a file or feature newer than it) is listed as
# "old failed" and not counted as a difference. Not part of ctest: it builds another commit.
# PACE_COMPARE_FRAMES (default 1,24,48) chooses the frames; PACE_COMPARE_KEEP=1 keeps the frames in
# the output folder (default /tmp/pace-compare-with-commit, PACE_COMPARE_OUT).
set -uo pipefail
cd "$(dirname "$0")/.."
root=$PWD

if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: scripts/compare_with_commit.sh OLD_COMMIT [NEW_PACE]" >&2
  exit 2
fi
old_commit=$(git rev-parse --verify "$1^{commit}") || {
  echo "compare_with_commit.sh: '$1' names no commit" >&2
  exit 2
}
frames=${PACE_COMPARE_FRAMES:-1,24,48}
out=${PACE_COMPARE_OUT:-/tmp/pace-compare-with-commit}
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# Objects compiled in one worktree are reused in another (ccache rewrites paths below this base).
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$root")}

# build_pace SOURCE_DIR BUILD_DIR: the pace target, Release; a build directory configured before
# keeps its options (only the executable is built either way).
build_pace() {
  if [ ! -f "$2/CMakeCache.txt" ]; then
    cmake -S "$1" -B "$2" -DCMAKE_BUILD_TYPE=Release -DPACE_BUILD_TESTS=OFF -DPACE_BUILD_BENCHMARKS=OFF \
      -DPACE_BUILD_PYTHON=OFF --no-warn-unused-cli "${launcher[@]}" >/dev/null || return 1
  fi
  cmake --build "$2" -j"$(nproc 2>/dev/null || echo 2)" --target pace >/dev/null
}

new_pace=${2:-$root/build/tools/pace}
if [ ! -x "$new_pace" ]; then
  echo "== building this tree's pace in build/"
  build_pace "$root" "$root/build" || {
    echo "compare_with_commit.sh: this tree's pace did not build" >&2
    exit 1
  }
fi

# Beside this worktree (inside CCACHE_BASEDIR, at the same depth), so that ccache finds the objects
# any earlier build of the old commit left, wherever its worktree was.
old_tree=$(mktemp -d "$(dirname "$root")/pace-old-XXXXXX")
rmdir "$old_tree"
cleanup() { git -C "$root" worktree remove --force "$old_tree" >/dev/null 2>&1 || rm -rf "$old_tree"; }
trap cleanup EXIT
echo "== building $(git log -1 --format='%h %s' "$old_commit" | cut -c1-100) in $old_tree"
git worktree add --detach "$old_tree" "$old_commit" >/dev/null 2>&1 || {
  echo "compare_with_commit.sh: cannot add a worktree for $old_commit" >&2
  exit 1
}
build_pace "$old_tree" "$old_tree/build" || {
  echo "compare_with_commit.sh: $old_commit's pace did not build" >&2
  exit 1
}
old_pace=$old_tree/build/tools/pace

rm -rf "$out"
mkdir -p "$out"
compared=0 differing=0 old_failed=0 new_failed=0
IFS=, read -ra frame_list <<<"$frames"
printf '%-28s %-12s %s\n' "input" "variant" "result"
for input in scenes/*.json tests/gltf/assets/*.glb tests/gltf/assets/*.gltf; do
  name=$(basename "$input")
  name=${name%.*}
  for variant in exr png exr-threads1 png-threads1; do
    ext=${variant%%-*}
    options=()
    [ "$variant" != "$ext" ] && options=(--threads 1)
    prefix=$out/$name-$variant
    if ! "$old_pace" render "$input" --frames "$frames" -o "$prefix-old.####.$ext" --quiet "${options[@]}" \
      >"$prefix-old.log" 2>&1; then
      printf '%-28s %-12s %s\n' "$name" "$variant" "old failed: $(head -n 1 "$prefix-old.log")"
      old_failed=$((old_failed + 1))
      continue
    fi
    if ! "$new_pace" render "$input" --frames "$frames" -o "$prefix-new.####.$ext" --quiet "${options[@]}" \
      >"$prefix-new.log" 2>&1; then
      printf '%-28s %-12s %s\n' "$name" "$variant" "NEW FAILED: $(head -n 1 "$prefix-new.log")"
      new_failed=$((new_failed + 1))
      continue
    fi
    different=()
    for frame in "${frame_list[@]}"; do
      number=$(printf '%04d' "$frame")
      old_file=$prefix-old.$number.$ext new_file=$prefix-new.$number.$ext
      compared=$((compared + 1))
      if [ "$ext" = png ]; then
        cmp -s "$old_file" "$new_file" || oiiotool --iconfig oiio:UnassociatedAlpha 1 "$old_file" \
          --iconfig oiio:UnassociatedAlpha 1 "$new_file" --fail 0 --failpercent 0 --warn 0 --diff >/dev/null 2>&1 ||
          different+=("$frame")
      else
        idiff -fail 0 -failpercent 0 -warn 0 "$old_file" "$new_file" >/dev/null 2>&1 || different+=("$frame")
      fi
    done
    if [ ${#different[@]} -eq 0 ]; then
      printf '%-28s %-12s %s\n' "$name" "$variant" "same (frames $frames)"
    else
      printf '%-28s %-12s %s\n' "$name" "$variant" "DIFFERENT: frames ${different[*]}"
      differing=$((differing + ${#different[@]}))
    fi
  done
done
[ "${PACE_COMPARE_KEEP:-0}" = 1 ] || rm -rf "$out"
echo "$compared frame pairs compared, $differing differ; $new_failed renders failed with this tree only," \
  "$old_failed inputs/variants the old commit could not render"
[ "$differing" -eq 0 ] && [ "$new_failed" -eq 0 ]
