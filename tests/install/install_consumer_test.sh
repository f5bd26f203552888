#!/usr/bin/env bash
# `cmake --install` of a pace build into a temporary prefix, then a consumer project (consumer/)
# configured against that prefix alone, built with no C++ standard of its own, and run.
# Usage: install_consumer_test.sh CMAKE BUILD_DIR CONSUMER_SOURCE CXX_COMPILER RENDERER_BUILT
set -euo pipefail
cmake=$1 build=$2 consumer=$3 cxx=$4 renderer=$5
work=$(mktemp -d "${TMPDIR:-/tmp}/pace-install-test-XXXXXX")
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

prefix=$work/prefix
"$cmake" --install "$build" --prefix "$prefix" >"$work/install.log" 2>&1 || {
  cat "$work/install.log"
  fail "cmake --install into $prefix failed"
  exit 1
}
[ -f "$prefix/include/pace/anim/path.h" ] || fail "the anim headers are not installed (include/pace/anim/path.h)"
[ -n "$(find "$prefix" -path '*/cmake/pace/paceConfig.cmake')" ] || fail "no cmake/pace/paceConfig.cmake under $prefix"
case $renderer in
  ON | on | TRUE | true | 1)
    [ -x "$prefix/bin/pace" ] || fail "the pace executable is not installed (bin/pace)"
    [ -f "$prefix/share/pace/scenes/preview.json" ] || fail "the scenes are not installed (share/pace/scenes/preview.json)"
    # The tool commands come from the installed module (docs/executables.md), found from bin/pace.
    "$prefix/bin/pace" compare --help >/dev/null 2>"$work/tool.log" ||
      { cat "$work/tool.log"; fail "the installed pace cannot load its tool commands (lib/pace/pace_tools.so)"; }
    ;;
esac

# Only the temporary prefix (and the system, for glm) is searched: not this build or source tree.
if ! "$cmake" -S "$consumer" -B "$work/consumer-build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$work/configure.log" 2>&1; then
  cat "$work/configure.log"
  fail "the consumer does not configure: find_package(pace) against $prefix"
  exit 1
fi
if ! "$cmake" --build "$work/consumer-build" >"$work/build.log" 2>&1; then
  cat "$work/build.log"
  fail "the consumer does not build against pace::anim without a C++ standard of its own"
  exit 1
fi

# Hermite basis at u = 0.5: h00 = h01 = 1/2, h10 = 1/8, h11 = -1/8, and for the derivative
# h00' = -3/2, h01' = 3/2, h10' = h11' = -1/4. With p0 = 0, m0 = (4, 0, 0), p1 = (4, 2, 8),
# m1 = (0, 4, 0): x = p1/2 + m0/8 - m1/8 = (2.5, 0.5, 4), dx/du = 3/2 p1 - (m0 + m1)/4 = (5, 2, 12).
expected="position 2.5 0.5 4 derivative 5 2 12"
actual=$("$work/consumer-build/consumer")
[ "$actual" = "$expected" ] || fail "the consumer printed \"$actual\", expected \"$expected\""

if [ "$failures" -gt 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "ok: installed into a temporary prefix; the consumer found pace, built and printed \"$actual\""
