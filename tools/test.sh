#!/usr/bin/env bash
# Installs what is missing, builds pace and runs every test: the README's second command, and CI's.
# In CI (CI=true) warnings are errors. PACE_TEST_SANITIZERS=1 (CI's default) also runs the whole suite
# under AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/; PACE_TEST_FUZZ=1 (CI's default)
# runs the libFuzzer targets (tests/fuzz/run_fuzzers.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

bash tools/setup.sh

jobs=$(nproc 2>/dev/null || echo 2)
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
# ccache, when installed, makes rebuilds of unchanged sources (a second build directory, a re-run)
# nearly free; without it nothing changes.
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

if [ "${CI:-}" = "true" ]; then
  echo "== format"
  bash tools/format.sh --check
fi

# anim is pure math: it must configure, build and pass its tests with none of the renderer's
# libraries (find_package of each is disabled, as if they were not installed).
echo "== anim alone (no Embree, OpenImageIO, TBB, fmt, JSON or CLI11) in build-anim/"
cmake -S . -B build-anim -DCMAKE_BUILD_TYPE=Release -DPACE_WERROR=$werror -DPACE_BUILD_RENDERER=OFF \
  -DPACE_BUILD_BENCHMARKS=OFF "${launcher[@]}" --no-warn-unused-cli \
  -DCMAKE_DISABLE_FIND_PACKAGE_embree=ON -DCMAKE_DISABLE_FIND_PACKAGE_OpenImageIO=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_TBB=ON -DCMAKE_DISABLE_FIND_PACKAGE_fmt=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON -DCMAKE_DISABLE_FIND_PACKAGE_CLI11=ON >/dev/null
cmake --build build-anim -j"$jobs"
ctest --test-dir build-anim --output-on-failure -j"$jobs"

echo "== build (Release) in build/"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPACE_WERROR=$werror "${launcher[@]}" >/dev/null
cmake --build build -j"$jobs"
echo "== tests"
ctest --test-dir build --output-on-failure -j"$jobs"

if [ "${PACE_TEST_SANITIZERS:-${CI:-false}}" = "1" ] || [ "${PACE_TEST_SANITIZERS:-${CI:-false}}" = "true" ]; then
  echo "== build with AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/"
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPACE_SANITIZE=ON -DPACE_BUILD_BENCHMARKS=OFF \
    -DPACE_WERROR=$werror "${launcher[@]}" >/dev/null
  cmake --build build-asan -j"$jobs"
  echo "== tests under sanitizers"
  # Suppressions cover only uninstrumented third-party libraries (tests/sanitizers/*.supp).
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    LSAN_OPTIONS=suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs"
fi

# libFuzzer (clang) on the scene loader and the curves, 60 s each (PACE_FUZZ_SECONDS), in build-fuzz/.
if [ "${PACE_TEST_FUZZ:-${CI:-false}}" = "1" ] || [ "${PACE_TEST_FUZZ:-${CI:-false}}" = "true" ]; then
  PACE_FUZZ_JOBS=$jobs bash tests/fuzz/run_fuzzers.sh "${PACE_FUZZ_SECONDS:-60}"
fi
