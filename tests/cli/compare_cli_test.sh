#!/usr/bin/env bash
# `pace compare` end to end, through the real executable: one run per exit code (beside
# /usr/bin/idiff on the same files where idiff has that code), and sequences frame by frame.
# The full table of image pairs and thresholds against idiff runs in process
# (test_compare_images.cpp, test_compare_command.cpp). Usage: compare_cli_test.sh PACE_EXECUTABLE
set -euo pipefail
pace=$(realpath "${1:?usage: compare_cli_test.sh PACE_EXECUTABLE}")  # the checks run in a scratch directory
source "$(dirname "$0")/cli_test_lib.sh"
cd "$work"

# Fixtures, made by oiiotool (set -e: a fixture that cannot be made stops the test). A is a 32x32
# ramp; each B differs from it in one way.
oiiotool --pattern fill:topleft=0.1,0.2,0.3:topright=0.9,0.5,0.2:bottomleft=0.2,0.8,0.4:bottomright=0.6,0.1,0.9 \
  32x32 3 -d float -o a.exr
oiiotool a.exr -d uint8 -o a.png
cp a.exr same.exr
oiiotool a.exr --box:color=1,1,1:fill=1 3,3,4,4 -d float -o box.exr  # 4 pixels far off
oiiotool a.png --resize 32x30 -o small.png                          # another size
for fixture in a.exr a.png box.exr small.png; do
  oiiotool --info "$fixture" > /dev/null || { echo "FAIL fixture $fixture is not a readable image"; exit 1; }
done
cmp -s a.exr box.exr && { echo "FAIL fixture box.exr equals a.exr"; exit 1; }

# pace_like_idiff NAME CODE ARGS...: idiff and pace compare, given the same thresholds and files,
# both exit with CODE (idiff's flags are pace's with one dash).
pace_like_idiff() {
  local name=$1 code=$2; shift 2
  local idiff_args=() arg
  for arg in "$@"; do [[ "$arg" == --* ]] && idiff_args+=("${arg#-}") || idiff_args+=("$arg"); done
  check "$name: idiff exits $code" test "$(exit_code idiff "${idiff_args[@]}")" -eq "$code"
  check "$name: pace compare exits $code" test "$(exit_code "$pace" compare "$@")" -eq "$code"
}
pace_like_idiff "identical" 0 a.exr same.exr
pace_like_idiff "4 of 1024 pixels over --hardwarn, --failpercent 100" 1 \
  --fail 0.004 --failpercent 100 --hardwarn 0.005 --warnpercent 100 a.exr box.exr
pace_like_idiff "4 pixels far off" 2 a.exr box.exr
pace_like_idiff "a missing file" 4 a.png missing.png
# idiff 2.4 has no size check (it compares the union of both windows and fails, 2); pace names the
# cause with idiff's own ErrDifferentSize, 3.
check "another size: pace compare exits 3" test "$(exit_code "$pace" compare a.png small.png)" -eq 3
check "  ... naming both sizes" grep -q "32x32.*32x30" <("$pace" compare a.png small.png || true)
# Usage errors and bad input have their own code, 5, apart from idiff's verdicts.
check "an unknown option: exit 5" test "$(exit_code "$pace" compare a.png a.png --no-such-option)" -eq 5
check "  ... one line on stderr" test "$(wc -l < "$work/stderr")" -eq 1

# Sequences.
mkdir -p render golden
for f in 1 2 3; do
  oiiotool a.png --addc "0.0$f" -o "render/ball.000$f.png"
  cp "render/ball.000$f.png" "golden/ball.000$f.png"
done
# expect NAME CODE ARGS...: pace compare ARGS exits with CODE; its output is in seq.out.
expect() {
  local name=$1 code=$2; shift 2
  set +e
  "$pace" compare "$@" > seq.out 2>&1
  local got=$?
  set -e
  check "$name: exit $code (got $got)" test "$got" -eq "$code"
}
expect "equal sequences, #### beside %04d" 0 'render/ball.####.png' 'golden/ball.%04d.png'
check "  ... a PASS line per frame" grep -q "^frame 2: PASS" seq.out
check "  ... and the summary" grep -q "^3 frames compared: 3 passed, 0 warned, 0 failed$" seq.out

oiiotool a.png --addc 0.5 -o render/ball.0003.png
expect "frame 3 differs" 2 'render/ball.####.png' 'golden/ball.####.png' --diff 'diff/ball.####.exr'
check "  ... a difference image for frame 3" test -f diff/ball.0003.exr
check "  ... none for the passing frames" test ! -e diff/ball.0001.exr -a ! -e diff/ball.0002.exr
expect "--frames 1-2 leaves frame 3 out" 0 'render/ball.####.png' 'golden/ball.####.png' --frames 1-2

rm golden/ball.0002.png
expect "a missing frame" 4 'render/ball.####.png' 'golden/ball.####.png' --frames 1-2
check "  ... is named" grep -q "golden/ball.0002.png" seq.out
expect "--frames 1-3x2 compares 1 and 3" 2 'render/ball.####.png' 'golden/ball.####.png' --frames 1-3x2
expect "a plain --diff for a sequence is bad input" 5 'render/ball.####.png' 'golden/ball.####.png' --diff d.exr
finish
