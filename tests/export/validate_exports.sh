#!/usr/bin/env bash
# Every scene in scenes/ and tests/export/scenes/, and every glTF asset in tests/gltf/assets/ as a
# scene of its own, exported by `pace export` (as .glb; the preview and textured.gltf also as .gltf)
# passes the Khronos glTF Validator (tests/js/gltf_validate.mjs) with 0 errors.
#   validate_exports.sh PACE SOURCE_DIR
set -euo pipefail
pace=$1
source_dir=$2
source "$source_dir/tests/cli/cli_test_lib.sh"
files=()
for scene in "$source_dir"/scenes/*.json; do
  name=$(basename "$scene" .json)
  check "export $name" "$pace" export "$scene" -o "$work/$name.glb" --quiet
  files+=("$work/$name.glb")
done
for scene in "$source_dir"/tests/export/scenes/*.json; do
  name=test_$(basename "$scene" .json)
  check "export $name" "$pace" export "$scene" -o "$work/$name.glb" --quiet
  files+=("$work/$name.glb")
done
for asset in "$source_dir"/tests/gltf/assets/*.gl[tb]*; do
  name=asset_$(basename "${asset%.*}")
  check "export $name" "$pace" export "$asset" -o "$work/$name.glb" --quiet
  files+=("$work/$name.glb")
done
check "export textured.gltf as .gltf" "$pace" export "$source_dir/tests/gltf/assets/textured.gltf" \
  -o "$work/textured.gltf" --quiet
files+=("$work/textured.gltf")
check "export preview as .gltf" "$pace" export "$source_dir/scenes/preview.json" -o "$work/preview.gltf" --quiet
files+=("$work/preview.gltf")
check "validator: 0 errors in ${#files[@]} files" node "$source_dir/tests/js/gltf_validate.mjs" "${files[@]}"
finish
