#!/usr/bin/env bash
# tests/check_skips.py can fail: a ctest run of a small project with one passing and one skipped
# test (exit 77) fails the CI check (--fail) when the allow-list does not name the skipped test,
# passes when it does (printing the reason), and passes without --fail (outside CI).
# Usage: check_skips_selftest.sh SOURCE_DIR
set -euo pipefail
check_skips=$1/tests/check_skips.py
source "$1/tests/cli/cli_test_lib.sh"

cat >"$work/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.21)
project(skips NONE)
enable_testing()
add_test(NAME "passes" COMMAND true)
add_test(NAME "skips: reference missing" COMMAND sh -c "echo 'no reference here'; exit 77")
set_tests_properties("skips: reference missing" PROPERTIES SKIP_RETURN_CODE 77)
CMAKE
cmake -S "$work" -B "$work/build" >/dev/null
ctest --test-dir "$work/build" --output-junit "$work/junit.xml" >/dev/null

echo "# nothing allowed" >"$work/none.txt"
echo "skips: reference missing | the reference is not installed in this selftest" >"$work/allowed.txt"
echo "skips: reference missing, with no reason" >"$work/malformed.txt"

code=$(exit_code python3 "$check_skips" "$work/junit.xml" "$work/none.txt" --fail)
check "a skip the allow-list does not name fails the CI check" test "$code" -eq 1
code=$(exit_code python3 "$check_skips" "$work/junit.xml" "$work/none.txt")
check "  ... and is only listed outside CI" test "$code" -eq 0
out=$(python3 "$check_skips" "$work/junit.xml" "$work/allowed.txt" --fail)
check "an allowed skip passes, printed with its reason" \
  test "$out" = "skipped, allowed: skips: reference missing (SKIP_RETURN_CODE=77): the reference is not installed in this selftest"
code=$(exit_code python3 "$check_skips" "$work/junit.xml" "$work/malformed.txt" --fail)
check "a malformed allow-list line is refused (exit 2), naming file:line" \
  bash -c "test $code -eq 2 && grep -q 'malformed.txt:1: expected' '$work/stderr'"
finish
