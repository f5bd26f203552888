#!/usr/bin/env bash
# Installs what is missing, builds pace and runs every test: the README's second command, and CI's.
# In CI (CI=true) warnings are errors, and a skipped test fails the run unless tests/allowed_skips.txt
# names it (the allowed skips are listed at the end, with their reasons). PACE_TEST_SANITIZERS=1 (CI's default) also runs the unit and
# in-process tests under AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/;
# PACE_TEST_FUZZ=1 (CI's default) runs the libFuzzer targets (tests/fuzz/run_fuzzers.sh). Each phase
# prints its wall time, and a table of them ends the run.
set -euo pipefail
cd "$(dirname "$0")/.."

jobs=$(nproc 2>/dev/null || echo 2)
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
# ccache, when installed, makes rebuilds of unchanged sources (a second build directory, a re-run)
# nearly free; without it nothing changes.
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
enabled() { [ "${1:-}" = "1" ] || [ "${1:-}" = "true" ]; }

# phase NAME COMMAND...: runs COMMAND under NAME, timed.
timings=()
phase() {
  local name=$1 started=$SECONDS
  shift
  echo "== $name"
  "$@"
  timings+=("$(printf '%6d s  %s' $((SECONDS - started)) "$name")")
}
# Each ctest run's skipped tests, as tests/check_skips.py lists them (allowed or not).
skip_report=$(mktemp)
report_timings() {
  echo "== skipped tests (allowed in CI only when tests/allowed_skips.txt names them)"
  if [ -s "$skip_report" ]; then cat "$skip_report"; else echo "none"; fi
  rm -f "$skip_report"
  echo "== phases (wall time)"
  printf '%s\n' "${timings[@]}"
  echo "$(printf '%6d s' "$SECONDS")  in all"
}
trap report_timings EXIT

# run_ctest DIR [CTEST OPTIONS...]: every test of the build tree DIR (a run that finds none fails),
# then its skipped tests (exit 77, or not run) checked against tests/allowed_skips.txt through
# ctest's JUnit report: in CI one that is not allowed fails the run.
run_ctest() {
  local dir=$1
  shift
  ctest --test-dir "$dir" --output-on-failure --no-tests=error -j"$jobs" --output-junit "$PWD/$dir/ctest-junit.xml" "$@"
  local strict=()
  [ "${CI:-}" = "true" ] && strict=(--fail)
  python3 tests/check_skips.py "$dir/ctest-junit.xml" tests/allowed_skips.txt "${strict[@]}" | tee -a "$skip_report"
}

phase "setup (Debian packages, with the tests' references)" bash scripts/setup.sh --test

if [ "${CI:-}" = "true" ]; then
  phase "format" bash scripts/format.sh --check
fi

# anim is pure math: it must configure, build and pass its tests with none of the renderer's
# libraries (find_package of each is disabled, as if they were not installed). With ccache, the
# Release build below reuses these objects.
anim_alone() {
  cmake -S . -B build-anim -DCMAKE_BUILD_TYPE=Release -DPACE_WERROR=$werror -DPACE_BUILD_RENDERER=OFF \
    -DPACE_BUILD_BENCHMARKS=OFF "${launcher[@]}" --no-warn-unused-cli \
    -DCMAKE_DISABLE_FIND_PACKAGE_embree=ON -DCMAKE_DISABLE_FIND_PACKAGE_OpenImageIO=ON \
    -DCMAKE_DISABLE_FIND_PACKAGE_TBB=ON -DCMAKE_DISABLE_FIND_PACKAGE_fmt=ON \
    -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON -DCMAKE_DISABLE_FIND_PACKAGE_CLI11=ON >/dev/null
  cmake --build build-anim -j"$jobs"
  run_ctest build-anim
}
phase "anim alone (no Embree, OpenImageIO, TBB, fmt, JSON or CLI11) in build-anim/" anim_alone

# Tests and benchmarks on (scripts/preview.sh configures the same build/ without them).
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPACE_WERROR=$werror -DPACE_BUILD_TESTS=ON -DPACE_BUILD_BENCHMARKS=ON \
  "${launcher[@]}" >/dev/null
phase "build (Release) in build/" cmake --build build -j"$jobs"
phase "tests (Release): every test" run_ctest build

if enabled "${PACE_TEST_SANITIZERS:-${CI:-false}}"; then
  # The sanitizers look for memory and undefined-behaviour errors in pace's own code, which the
  # in-process tests reach; the end-to-end tests (PACE_END_TO_END_TESTS) and the cross-checks that
  # run reference programs (label "reference") repeat the Release pass's verdicts at several times
  # the cost, so they run there only. The libraries are a unity build, and each test executable
  # runs once (PACE_TEST_EACH_CASE=OFF): an instrumented process takes seconds to start. The tests
  # are unity builds too (PACE_UNITY_TESTS; tests/CMakeLists.txt says which files stay alone).
  # No Python module: Debian's python3 cannot load an instrumented one (the sanitizer runtime must
  # come first); the Release pass runs its tests.
  # -O1, as AddressSanitizer's documentation advises, and -g1 (line tables only: file:line in every
  # stack frame, no variable info): the build costs about half its CPU time at -O2 -g.
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
    -DPACE_SANITIZE=ON -DPACE_BUILD_BENCHMARKS=OFF -DPACE_BUILD_PYTHON=OFF \
    -DPACE_END_TO_END_TESTS=OFF -DPACE_TEST_EACH_CASE=OFF -DCMAKE_UNITY_BUILD=ON -DPACE_UNITY_TESTS=ON -DPACE_WERROR=$werror \
    "${launcher[@]}" >/dev/null
  phase "build with AddressSanitizer + UndefinedBehaviorSanitizer (unity) in build-asan/" \
    cmake --build build-asan -j"$jobs"
  # Suppressions cover only uninstrumented third-party libraries (tests/sanitizers/*.supp).
  sanitized_tests() {
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      LSAN_OPTIONS=suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0 \
      run_ctest build-asan -LE reference
  }
  phase "tests under sanitizers: in-process tests" sanitized_tests
fi

# libFuzzer (clang) on the scene loader and the curves, 60 s each (PACE_FUZZ_SECONDS), side by side,
# in build-fuzz/.
if enabled "${PACE_TEST_FUZZ:-${CI:-false}}"; then
  phase "fuzz (build, then ${PACE_FUZZ_SECONDS:-60} s per fuzzer)" \
    env PACE_FUZZ_JOBS="$jobs" bash tests/fuzz/run_fuzzers.sh "${PACE_FUZZ_SECONDS:-60}"
fi
