#!/usr/bin/env bash
# glTF assets through the `pace` executable (docs/gltf.md): pace render and pace speed take an asset
# where they take a scene, with --camera, --animation and --fps; the file's camera sets the image's
# aspect; bad input exits 2 with one line and writes nothing. Assets: tests/gltf/assets/.
# Usage: gltf_cli_test.sh PACE SOURCE_DIR
set -euo pipefail
pace=$1
source_dir=$2
assets=$source_dir/tests/gltf/assets
source "$(dirname "$0")/cli_test_lib.sh"

# pace render: the default range's first frames through the file's camera (16:9, 640 wide).
"$pace" render "$assets/skin.glb" --frames 0-2 -o "$work/skin/frame.####.png" --quiet
check "render writes the frames asked for" test "$(ls "$work/skin" | wc -l)" -eq 3
check "  ... 640x360 RGBA from the camera's aspect" bash -c "oiiotool --info '$work/skin/frame.0001.png' | grep -Eq '640 x +360, 4 channel'"
"$pace" render "$assets/morph.gltf" --frames 12 --width 320 -o "$work/morph.####.exr" --quiet
check "--width alone keeps the aspect (morph.gltf: xmag/ymag = 16/9)" bash -c "oiiotool --info '$work/morph.0012.exr' | grep -Eq '320 x +180'"
check "the skinned limb covers part of the frame" python3 - "$work/skin/frame.0001.png" <<'PY'
import subprocess, sys
out = subprocess.run(["oiiotool", sys.argv[1], "--printstats"], capture_output=True, text=True).stdout
avg = [line for line in out.splitlines() if "Stats Avg" in line][0].split()
alpha = float(avg[5])  # of 255
assert 5 < alpha < 200, alpha
PY
# The default range: round(t_min·fps) … round(t_max·fps); --fps rescales it; --animation picks one.
"$pace" render "$assets/hierarchy.glb" --animation limb --width 64 -o "$work/limb/f.####.png" --quiet --frames 12
check "--animation by name renders" test -e "$work/limb/f.0012.png"
"$pace" render "$assets/hierarchy.glb" --camera follow_cam --width 64 -o "$work/follow.####.png" --quiet --frames 0
check "--camera by node name renders" test -e "$work/follow.0000.png"

# pace speed --json: the documented shape for assets.
"$pace" speed "$assets/hierarchy.glb" --json > "$work/hierarchy.json"
check "speed --json: animated nodes with rotation, names by the rule" python3 - "$work/hierarchy.json" <<'PY'
import json, math, sys
d = json.load(open(sys.argv[1]))
names = [o["name"] for o in d["objects"]]
assert names[:3] == ["root", "arm", "hand"], names
assert "tip#5" in names and "tip#6" in names and "#7" in names, names
assert "static_prop" not in names, names
o = d["objects"][0]
assert o["timing"] == "asset" and o["steps"] == "world-distance"
f = o["frames"]
assert f[0]["frame"] == 0 and f[-1]["frame"] == 60, (f[0]["frame"], f[-1]["frame"])
assert abs(f[12]["time"] - 0.5) < 1e-12 and f[12]["u"] == f[12]["time"]
assert {"position", "rotation", "s", "speed", "step", "screen", "screen_step"} <= f[12].keys()
q = f[12]["rotation"]
assert abs(math.sqrt(sum(c * c for c in q)) - 1) < 1e-12 and q[3] >= 0
assert abs(f[-1]["s"] - o["length"]) < 1e-12
PY
"$pace" speed "$assets/samplers.glb" --json --fps 30 --frames 0-10 > "$work/samplers30.json"
check "speed --fps 30: time = frame / 30" python3 -c "
import json; d = json.load(open('$work/samplers30.json')); f = d['objects'][0]['frames']
assert len(f) == 11 and abs(f[3]['time'] - 0.1) < 1e-12"

# Bad input: exit 2, one line, nothing written.
printf '{"asset": {"version": "2.0"}, "nodes": [}' > "$work/broken.gltf"
check "broken JSON: exit 2" test "$(exit_code "$pace" render "$work/broken.gltf" -o "$work/bad/f.####.png")" -eq 2
check "  ... one line naming file, line and column" bash -c "test \$(wc -l < '$work/stderr') -eq 1 && grep -q 'broken.gltf: 1:41: invalid JSON' '$work/stderr'"
check "  ... no frame written" test ! -e "$work/bad"
check "an unknown animation: exit 2" test "$(exit_code "$pace" speed "$assets/hierarchy.glb" --animation walk)" -eq 2
check "  ... naming what there is" grep -q 'hierarchy.glb: --animation: no animation named "walk" (the asset has 0 "root_motion", 1 "limb")' "$work/stderr"
check "an unknown camera: exit 2" test "$(exit_code "$pace" render "$assets/skin.glb" --camera nope -o "$work/bad/f.####.png")" -eq 2
check "asset options on a scene file: exit 2" test "$(exit_code "$pace" render "$source_dir/scenes/preview.json" --fps 30 -o "$work/bad/f.####.png")" -eq 2
check "a missing asset: exit 2" test "$(exit_code "$pace" render "$work/none.glb" -o "$work/bad/f.####.png")" -eq 2
check "  ... no frame written" test ! -e "$work/bad"

finish
