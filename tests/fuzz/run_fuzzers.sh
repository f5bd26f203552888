#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan + coverage) in their own build directory,
# seeds the corpora and runs each fuzzer for a bounded time. Fails on any crash, uncaught exception,
# sanitizer report, leak, timeout (hang), out-of-memory or violated property (NaN, range, ...).
#
# Usage: tests/fuzz/run_fuzzers.sh [seconds per fuzzer, default 60]
# Environment:
#   PACE_FUZZ_BUILD_DIR   build directory (default <repo>/build-fuzz)
#   PACE_FUZZ_WORK_DIR    corpora and crash files (default <build dir>/fuzz-work; kept between runs,
#                         so that coverage accumulates)
#   PACE_FUZZ_TARGETS     which fuzzers (default "fuzz_curves fuzz_scene_loader fuzz_gltf_loader")
#   PACE_FUZZ_JOBS        build parallelism, and fuzzers run at once (default: nproc)
# A failing input is left as <work dir>/<fuzzer>/crash-* (or timeout-*, leak-*, oom-*); replay it
# with `<build dir>/tests/fuzz/<fuzzer> <file>` (PACE_FUZZ_DUMP=1 prints what fuzz_curves decoded).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
seconds=${1:-60}
build=${PACE_FUZZ_BUILD_DIR:-$repo/build-fuzz}
work=${PACE_FUZZ_WORK_DIR:-$build/fuzz-work}
targets=${PACE_FUZZ_TARGETS:-fuzz_curves fuzz_scene_loader fuzz_gltf_loader}
jobs=${PACE_FUZZ_JOBS:-$(nproc 2>/dev/null || echo 2)}

echo "== fuzz: build ($targets) with clang++ in $build"
# A unity build: the libraries compile several files at a time.
cmake -S "$repo" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DPACE_BUILD_PYTHON=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_UNITY_BUILD=ON \
  -DPACE_BUILD_FUZZERS=ON -DPACE_BUILD_TESTS=OFF -DPACE_BUILD_BENCHMARKS=OFF >/dev/null
# shellcheck disable=SC2086
cmake --build "$build" -j"$jobs" --target $targets

# Seeds: every scene we ship, every malformed one of the bad-input catalogue, and tests/fuzz/seeds/
# (small valid scenes, one feature each, so that mutations still load and reach evaluation); a dictionary of
# the scene format's keys and enum words, taken from the same files, so mutations speak its language.
seed_scene_corpus() {
  local corpus=$1 dict=$2
  mkdir -p "$corpus"
  cp "$repo"/scenes/*.json "$repo"/tests/bad_input/scenes/*.json "$here"/seeds/*.json "$corpus"/ 2>/dev/null || true
  {
    for token in '{' '}' '[' ']' ',' ':' 'true' 'false' 'null' '1e308' '-1e308' '1e-320' '0' '-0' '1' \
      '0.5' '1e999' '4294967296' '9007199254740993'; do
      printf '"%s"\n' "$token"
    done
    cat "$repo"/scenes/*.json "$repo"/tests/bad_input/scenes/*.json "$here"/seeds/*.json 2>/dev/null |
      grep -oE '"[A-Za-z_][A-Za-z0-9_.-]{0,40}"' | sort -u |
      sed -e 's/\\/\\\\/g' -e 's/"/\\"/g' -e 's/^/"/' -e 's/$/"/'
  } >"$dict"
}

# Seeds: the glTF test assets, the catalogue's glTF cases and tests/fuzz/seeds/gltf/ (small valid
# files, one feature each); a dictionary of glTF's keys and enum words from the same files.
seed_gltf_corpus() {
  local corpus=$1 dict=$2
  mkdir -p "$corpus"
  cp "$repo"/tests/gltf/assets/*.gl* "$repo"/tests/bad_input/scenes/gltf/*.gl* "$here"/seeds/gltf/*.gl* "$corpus"/ 2>/dev/null || true
  {
    for token in '{' '}' '[' ']' ',' ':' 'glTF' 'JSON' 'BIN' 'data:application/octet-stream;base64,' \
      'CUBICSPLINE' 'STEP' 'LINEAR' 'MASK' 'BLEND' '5120' '5121' '5122' '5123' '5125' '5126' '-1' '0' '1' '4294967295' \
      '1e308' '-1e308' '1e49' '1e-320' '0.5' '18446744073709551616' '9007199254740993'; do
      printf '"%s"\n' "$token"
    done
    cat "$repo"/tests/gltf/assets/*.gltf "$here"/seeds/gltf/*.gltf 2>/dev/null |
      grep -oE '"[A-Za-z_][A-Za-z0-9_]{0,40}"' | sort -u |
      sed -e 's/\\/\\\\/g' -e 's/"/\\"/g' -e 's/^/"/' -e 's/$/"/'
  } >"$dict"
}

# Each fuzzer runs in its own directory; up to PACE_FUZZ_JOBS of them at once (libFuzzer uses one
# core each), so two fuzzers on two cores take the time of one.
run_one() {
  local target=$1
  local dir="$work/$target"
  local corpus="$dir/corpus"
  mkdir -p "$corpus"
  local args=()
  case $target in
    fuzz_scene_loader)
      seed_scene_corpus "$corpus" "$dir/scene.dict"
      args+=(-dict="$dir/scene.dict" -max_len=16384)
      ;;
    fuzz_gltf_loader)
      seed_gltf_corpus "$corpus" "$dir/gltf.dict"
      args+=(-dict="$dir/gltf.dict" -max_len=65536)
      ;;
    fuzz_curves) ;;  # raw bytes decoded by fuzz_input.h: it grows its own corpus from nothing
  esac
  echo "== fuzz: $target for ${seconds}s (corpus $corpus: $(find "$corpus" -type f | wc -l) files)"
  rm -f "$dir"/crash-* "$dir"/timeout-* "$dir"/leak-* "$dir"/oom-*
  # -timeout: a single input taking longer is a hang; -rss_limit_mb: an input needing more is an
  # out-of-memory bug (a scene file must not be able to exhaust the machine). ASan checks leaks.
  (cd "$dir" && ASAN_OPTIONS=detect_leaks=1 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$build/tests/fuzz/$target" "${args[@]}" -max_total_time="$seconds" -timeout=25 \
    -rss_limit_mb=2560 -print_final_stats=1 "$corpus" >"$dir/log.txt" 2>&1)
}

report() {
  local target=$1 code=$2
  local dir="$work/$target"
  if [ "$code" -ne 0 ]; then
    echo "FAIL $target: see $dir/log.txt; failing input(s):"
    find "$dir" -maxdepth 1 -name 'crash-*' -o -maxdepth 1 -name 'timeout-*' -o -maxdepth 1 -name 'leak-*' \
      -o -maxdepth 1 -name 'oom-*' | sed 's/^/    /'
    grep -E 'ERROR|SUMMARY|runtime error|fuzz property violated|terminate called|what\(\)' "$dir/log.txt" |
      head -n 8 | sed 's/^/    /'
  else
    echo "ok   $target: $(grep -E '^stat::number_of_executed_units' "$dir/log.txt" | awk '{print $2}') runs," \
      "$(find "$dir/corpus" -type f | wc -l) corpus files"
  fi
}

status=0
running=()
for target in $targets; do
  run_one "$target" &
  running+=("$target:$!")
  # At most `jobs` at once: wait for the oldest before starting another.
  if [ ${#running[@]} -ge "$jobs" ]; then
    entry=${running[0]}
    running=("${running[@]:1}")
    code=0
    wait "${entry#*:}" || code=$?
    report "${entry%%:*}" "$code"
    [ "$code" -eq 0 ] || status=1
  fi
done
for entry in "${running[@]}"; do
  code=0
  wait "${entry#*:}" || code=$?
  report "${entry%%:*}" "$code"
  [ "$code" -eq 0 ] || status=1
done
exit $status
