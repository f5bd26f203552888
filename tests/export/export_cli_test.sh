#!/usr/bin/env bash
# `pace export` end to end: what it prints, --quiet, a glTF asset as the scene, and bad input — a
# scene that does not parse, a broken asset (as the scene, or placed by one), an output name that is
# not .gltf/.glb, an output that cannot be written: exit 2, one line on stderr naming the problem, no
# output file (not even a partial one), the scene file untouched.
#   export_cli_test.sh PACE SOURCE_DIR
set -euo pipefail
pace=$1
source_dir=$2
source "$source_dir/tests/cli/cli_test_lib.sh"
scene=$source_dir/scenes/crane.json
before=$(sha256sum "$scene")

"$pace" export "$scene" -o "$work/crane.glb" > "$work/stdout" 2> "$work/notes"
check "prints one summary line" grep -qE "crane.glb: 10 nodes, [0-9]+ triangles, 7 animated channels x 48 keys" "$work/stdout"
check "notes what glTF cannot hold" grep -q "note: /lights/2: an ambient light" "$work/notes"
check "writes a GLB" bash -c "head -c 4 '$work/crane.glb' | grep -q glTF"
"$pace" export "$scene" -o "$work/crane.gltf" --quiet > "$work/stdout" 2> /dev/null
check "--quiet prints nothing on stdout" test ! -s "$work/stdout"
check "writes glTF JSON" grep -q '"asset"' "$work/crane.gltf"

"$pace" export "$source_dir/tests/gltf/assets/skin.glb" -o "$work/skin.glb" > "$work/stdout" 2> "$work/notes"
check "an asset as the scene: one summary line" grep -qE "skin.glb: 7 nodes, 312 triangles, 4 animated channels x 25 keys" "$work/stdout"

# bad_case NAME EXPECTED_TEXT OUTPUT ARGS...
bad_case() {
  local name=$1 expected=$2 output=$3
  shift 3
  local code
  code=$(exit_code "$pace" export "$@")
  check "$name: exit 2" test "$code" = 2
  check "$name: one line naming it" bash -c "[ \$(wc -l < '$work/stderr') = 1 ] && grep -qF -- '$expected' '$work/stderr'"
  check "$name: no output" none_match "$output*" "$(dirname "$output")/.*pace-tmp*"
}
printf '{"fps": 24,}' > "$work/broken.json"
bad_case "scene that does not parse" "broken.json:1:12: invalid JSON" "$work/out.glb" "$work/broken.json" -o "$work/out.glb"
bad_case "output not .gltf/.glb" "expected a .gltf or .glb file name" "$work/out.obj" "$scene" -o "$work/out.obj"
printf 'glTF\x02\x00\x00\x00' > "$work/broken.glb"
bad_case "broken asset" "broken.glb: GLB header: truncated" "$work/out.glb" "$work/broken.glb" -o "$work/out.glb"
printf '{"camera": {"projection": "perspective", "position": [0, 1, 5], "look_at": [0, 0, 0]},
  "objects": [{"name": "rig", "shape": "gltf", "file": "broken.glb"}]}' > "$work/places_broken.json"
bad_case "scene placing a broken asset" "places_broken.json: /objects/0/file: " "$work/out.glb" \
  "$work/places_broken.json" -o "$work/out.glb"
bad_case "asset options on a scene file" "--camera, --animation and --fps are for glTF assets" "$work/out.glb" \
  "$scene" --fps 30 -o "$work/out.glb"
bad_case "an animation the asset lacks" "--animation: no animation named \"walk\"" "$work/out.glb" \
  "$source_dir/tests/gltf/assets/skin.glb" --animation walk -o "$work/out.glb"
touch "$work/a_file"
bad_case "unwritable output" "cannot write the output" "$work/a_file/out.glb" "$scene" -o "$work/a_file/out.glb"
code=$(exit_code "$pace" export "$work/missing.json" -o "$work/missing.glb")
check "missing scene: exit 2" test "$code" = 2
check "the scene file is untouched" test "$before" = "$(sha256sum "$scene")"
finish
