#!/usr/bin/env bash
# `pace speed`, `pace sheet` and `pace gif` end to end, through the real executable: the JSON
# shape, exit codes (0 uniform, 1 not, 2 bad input with one line naming the place), the pictures,
# and a sheet and a GIF made from frames `pace render` wrote. Usage: speed_cli_test.sh PACE SOURCE_DIR
set -euo pipefail
pace=$1
source_dir=$2
scenes=$source_dir/scenes
source "$(dirname "$0")/cli_test_lib.sh"

check "speed --help lists --check-uniform" bash -c "'$pace' speed --help | grep -q -- '--check-uniform'"

# JSON: the documented keys, one object per path object.
"$pace" speed "$scenes/ball_parametric_top.json" --json > "$work/speed.json"
check "--json has the documented shape" python3 - "$work/speed.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
o = d["objects"][0]
f = o["frames"][0]
assert d["scene"].endswith("ball_parametric_top.json")
assert o["name"] == "ball" and o["length"] > 0 and len(o["frames"]) == 25
assert {"frame", "time", "u", "s", "position", "speed", "screen"} <= f.keys()
assert f["frame"] == 1 and f["time"] == 0 and abs(f["screen"][0] - 26.667) < 1e-3 and f["screen"][1] == 160
assert o["frames"][-1]["speed"] == o["frames"][-2]["speed"] > 0 and o["frames"][-1]["step"] == 0  # the step into it
assert {"mean_step", "cv", "max_deviation"} <= o["summary"].keys()
PY
check "--csv has a header and a line per frame" test "$("$pace" speed "$scenes/ball_parametric_top.json" --csv | wc -l)" -eq 26
check "the table ends with a summary" bash -c "'$pace' speed '$scenes/side_by_side.json' | grep -c '^summary' | grep -qx 2"

# --check-uniform.
check "parametric side-by-side is not uniform: exit 1" test "$(exit_code "$pace" speed "$scenes/side_by_side.json" --check-uniform 0.01)" -eq 1
check "the failure names the object" grep -q "parametric: not uniform" "$work/stderr"
check "the constant-speed one is: exit 0" test "$(exit_code "$pace" speed "$scenes/side_by_side.json" --check-uniform 1e-5 --object constant_speed)" -eq 0
check "ball_constant_speed is uniform: exit 0" test "$(exit_code "$pace" speed "$scenes/ball_constant_speed.json" --check-uniform 1e-5)" -eq 0
# A still object (a path 1e-7 long beside one 10 long, under the uneven parametric timing) has no
# cv to fail: --check-uniform passes, and --json says "still": true with cv 0.
cat > "$work/still.json" <<'JSON'
{"frames": {"start": 1, "end": 25}, "camera": {"projection": "orthographic", "position": [0, 10, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "height": 12},
 "objects": [
  {"name": "traveller", "shape": "sphere", "position": {"path": {"type": "catmull-rom", "points": [[-5, 0, 0], [0, 0, 0], [5, 0, 0]]}}},
  {"name": "wobbler", "shape": "sphere", "position": {"path": {"type": "catmull-rom", "points": [[1, 0, 1], [1.00000001, 0, 1], [1.0000001, 0, 1]]},
   "timing": {"type": "parametric"}}}]}
JSON
check "a still object never fails --check-uniform: exit 0" test "$(exit_code "$pace" speed "$work/still.json" --check-uniform 1e-3)" -eq 0
check "  ... its JSON summary: \"still\": true, cv 0" python3 -c "
import json, subprocess, sys
summary = json.loads(subprocess.run([sys.argv[1], 'speed', sys.argv[2], '--json'], capture_output=True, text=True).stdout)['objects'][1]['summary']
assert summary['still'] is True and summary['cv'] == 0, summary" "$pace" "$work/still.json"

# Bad input: exit 2, one line naming the place.
check "an unknown object: exit 2" test "$(exit_code "$pace" speed "$scenes/side_by_side.json" --object nobody)" -eq 2
check "  ... one line naming it" bash -c "test \$(wc -l < '$work/stderr') -eq 1 && grep -q 'side_by_side.json: --object \"nobody\"' '$work/stderr'"
printf '{"camera": {"projection": "perspective", "position": [0, 1, 5], "look_at": [0, 0, 0]}, "objects": [{"name": "b", "shape": "sphear"}]}' > "$work/bad.json"
check "a bad scene: exit 2" test "$(exit_code "$pace" speed "$work/bad.json")" -eq 2
check "  ... naming file and JSON pointer" grep -q "bad.json:1:.*/objects/0/shape" "$work/stderr"
check "a missing scene: exit 2" test "$(exit_code "$pace" speed "$work/missing.json")" -eq 2

# Pictures.
"$pace" speed "$scenes/side_by_side.json" --plot "$work/plot.png" --compare-timing constant-speed \
  --strobe "$work/strobe.png" --strobe-every 6 > /dev/null
check "the speed graph is 900x500" bash -c "oiiotool --info '$work/plot.png' | grep -Eq '900 x +500'"
check "the strobe image has the scene's size" bash -c "oiiotool --info '$work/strobe.png' | grep -Eq '640 x +360'"

# Sheet and GIF from frames `pace render` wrote.
"$pace" render "$scenes/ball_parametric_top.json" --frames 1-6 -o "$work/frames/ball.####.png" --quiet
"$pace" sheet "$work/frames/ball.####.png" -o "$work/sheet.png" --columns 3
check "the sheet is 3x2 cells of 320x320" bash -c "oiiotool --info '$work/sheet.png' | grep -Eq '976 x +652'"
"$pace" gif "$work/frames/ball.####.png" -o "$work/preview.gif" --fps 12
check "the GIF has 6 subimages" bash -c "iinfo '$work/preview.gif' | grep -q '6 subimages'"
check "sheet of a pattern with no frames: exit 2" test "$(exit_code "$pace" sheet "$work/none.####.png" -o "$work/s.png")" -eq 2

finish
