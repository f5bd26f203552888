#!/usr/bin/env bash
# check_golden.sh must fail when a scene's golden frames are incomplete or of another range, and
# --orphans when a golden frame belongs to no scene. Runs it on doctored copies of tests/golden/
# (it stops before rendering, so no pace is needed). Usage: check_golden_selftest.sh SOURCE_DIR
set -euo pipefail
source_dir=$1
source "$source_dir/tests/cli/cli_test_lib.sh"
scene=ball_parametric_top  # frames 1-25: golden frames 1, 13, 25

# Runs a copy of the checker, with the scene's six golden frames beside it and `doctor` applied
# to them, with /bin/false as pace; its output is in $work/out.
run_doctored() {
  local doctor=$1
  local copy=$work/golden.$RANDOM
  mkdir -p "$copy/scenes"
  cp "$source_dir/tests/golden/check_golden.sh" "$source_dir/tests/golden/golden_frames.sh" "$copy/"
  cp "$source_dir/tests/golden/$scene".*.png "$source_dir/tests/golden/$scene".*.exr "$copy/"
  cp "$source_dir/scenes/$scene.json" "$copy/scenes/"
  (cd "$copy" && eval "$doctor")
  set +e
  bash "$copy/check_golden.sh" /bin/false "$copy/scenes/$scene.json" > "$work/out" 2>&1
  local code=$?
  set -e
  return $code
}
fails_with() { ! run_doctored "$2" && grep -q -- "$1" "$work/out"; }
check "a missing middle PNG fails" fails_with "$scene.0013.png is missing" "rm $scene.0013.png"
check "a missing last EXR fails" fails_with "$scene.0025.exr is missing" "rm $scene.0025.exr"
check "a frame of another range fails" fails_with "$scene.0012.png is not a golden frame" "cp $scene.0013.png $scene.0012.png"
check "a scene whose range changed fails" fails_with "$scene.0024.png is missing" \
  "sed -i 's/\"end\": 25/\"end\": 24/' scenes/$scene.json"
# The untouched set passes the file checks and goes on to render (where /bin/false fails).
run_doctored true || true
check "the complete set passes the file checks" bash -c "! grep -q 'missing\|not a golden frame\|problems' '$work/out'"

orphans=$work/orphans
mkdir -p "$orphans/scenes"
cp "$source_dir/tests/golden/check_golden.sh" "$source_dir/tests/golden/golden_frames.sh" "$orphans/"
touch "$orphans/gone.0001.png"
check "--orphans fails on a frame of no scene" bash -c "! bash '$orphans/check_golden.sh' --orphans '$orphans/scenes' > /dev/null"
finish
