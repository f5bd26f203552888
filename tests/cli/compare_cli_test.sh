#!/usr/bin/env bash
# `pace compare` end to end: the binary gives /usr/bin/idiff's exit code on image pairs made with
# oiiotool, and compares sequences frame by frame. Usage: compare_cli_test.sh PACE_EXECUTABLE
set -uo pipefail
pace=${1:?usage: compare_cli_test.sh PACE_EXECUTABLE}
pace=$(realpath "$pace")  # the checks run in a scratch directory
work=$(mktemp -d "${TMPDIR:-/tmp}/pace-compare-cli-XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# Image pairs: A is a 32x32 ramp; each B differs from it in one way. (The full table of pairs and
# thresholds runs in-process in test_compare_images.cpp; here the binary meets idiff on a few.)
oiiotool --pattern fill:topleft=0.1,0.2,0.3:topright=0.9,0.5,0.2:bottomleft=0.2,0.8,0.4:bottomright=0.6,0.1,0.9 \
  32x32 3 -d float -o a.exr
oiiotool a.exr -d uint8 -o a.png
cp a.exr same.exr
oiiotool a.exr --addc 0.002,-0.002,0.001 -d float -o noise.exr                       # under 0.004
oiiotool a.exr --box:color=1,1,1:fill=1 3,3,4,4 -d float -o box.exr                 # 4 pixels far off
oiiotool a.exr --addc 0.01,0,0 -d float -o tinted.exr                               # all over 0.004, under 0.012
oiiotool a.png --cshift +1+0 -o shift.png                                           # one-pixel shift
oiiotool a.png --resize 32x30 -o small.png                                          # another size
echo "not an image" > garbage.png

thresholds=(
  ""
  "fail 0.004 failpercent 0.02 hardfail 0.012"
  "fail 0.004 failpercent 20 hardfail 0.012"
  "fail 0.004 failpercent 100 hardwarn 0.005 warnpercent 100"
  "fail 0.004 failpercent 1 p 1"
)
pairs=("a.exr same.exr" "a.exr noise.exr" "a.exr box.exr" "a.exr tinted.exr" "a.png shift.png"
       "a.png small.png" "a.png garbage.png" "a.png missing.png")

for set in "${thresholds[@]}"; do
  idiff_args=() pace_args=()
  read -ra words <<< "$set"
  for ((i = 0; i < ${#words[@]}; i += 2)); do
    if [ "${words[i]}" = p ]; then idiff_args+=(-p); pace_args+=(-p); continue; fi
    idiff_args+=("-${words[i]}" "${words[i+1]}")
    pace_args+=("--${words[i]}" "${words[i+1]}")
  done
  for pair in "${pairs[@]}"; do
    read -r first second <<< "$pair"
    idiff "${idiff_args[@]}" "$first" "$second" > /dev/null 2>&1
    idiff_code=$?
    "$pace" compare "$first" "$second" "${pace_args[@]}" > pace.out 2>&1
    pace_code=$?
    expected=$idiff_code
    # idiff 2.4 has no size check: it compares the union of both windows (missing pixels black)
    # and gives whatever verdict that earns; pace reports idiff's ErrDifferentSize code 3.
    [ "$second" = small.png ] && expected=3
    [ "$pace_code" = "$expected" ] ||
      fail "pace compare $first $second [$set]: exit $pace_code, expected $expected (idiff $idiff_code): $(cat pace.out)"
  done
done

# Sequences.
mkdir -p render golden
for f in 1 2 3; do
  oiiotool a.png --addc "0.0$f" -o "render/ball.000$f.png"
  cp "render/ball.000$f.png" "golden/ball.000$f.png"
done
expect() {  # expect CODE ARGS...: pace compare ARGS exits with CODE
  local code=$1; shift
  "$pace" compare "$@" > seq.out 2>&1
  local got=$?
  [ "$got" = "$code" ] || fail "pace compare $*: exit $got, expected $code: $(cat seq.out)"
}
expect 0 'render/ball.####.png' 'golden/ball.%04d.png'
grep -q "^frame 2: PASS" seq.out || fail "no PASS line for frame 2: $(cat seq.out)"
grep -q "^3 frames compared: 3 passed, 0 warned, 0 failed$" seq.out || fail "summary: $(cat seq.out)"

oiiotool a.png --addc 0.5 -o render/ball.0003.png
expect 2 'render/ball.####.png' 'golden/ball.####.png' --diff 'diff/ball.####.exr'
[ -f diff/ball.0003.exr ] || fail "no difference image for the failing frame 3"
[ ! -e diff/ball.0001.exr ] && [ ! -e diff/ball.0002.exr ] || fail "difference image written for a passing frame"
expect 0 'render/ball.####.png' 'golden/ball.####.png' --frames 1-2

rm golden/ball.0002.png
expect 4 'render/ball.####.png' 'golden/ball.####.png' --frames 1-2
grep -q "golden/ball.0002.png" seq.out || fail "missing frame not named: $(cat seq.out)"
expect 2 'render/ball.####.png' 'golden/ball.####.png' --frames 1-3x2

if [ "$failures" -ne 0 ]; then echo "$failures compare CLI checks failed"; exit 1; fi
echo "compare CLI: all checks passed"
