#!/usr/bin/env bash
# The committed glTF test assets, and their copies under scenes/assets/, are what their generators
# make: regenerates them all in a temporary folder (generate_assets.sh) and compares byte for byte. Exit 0 same, 1 different
# (run bash tests/gltf/generate_assets.sh and commit), 77 Blender missing.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
command -v blender >/dev/null 2>&1 || { echo "check_assets_current: SKIP: blender not found" >&2; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bash "$here/generate_assets.sh" "$tmp" >/dev/null
status=0
for file in "$here"/assets/*.glb "$here"/assets/*.gltf "$here"/assets/*.bin; do
  name=$(basename "$file")
  if ! cmp -s "$file" "$tmp/$name"; then
    echo "check_assets_current: tests/gltf/assets/$name differs from what its generator makes" >&2
    status=1
  fi
done
# The default scenes' copies (scenes/assets/, installed with the scenes) are the same files.
for copy in "scenes/assets/turntable.gltf textured.gltf" "scenes/assets/limb.glb skin.glb"; do
  read -r scene_file generated <<<"$copy"
  if ! cmp -s "$here/../../$scene_file" "$tmp/$generated"; then
    echo "check_assets_current: $scene_file differs from $generated (copy it from tests/gltf/assets/)" >&2
    status=1
  fi
done
for file in "$tmp"/*; do
  [ -e "$here/assets/$(basename "$file")" ] || { echo "check_assets_current: $(basename "$file") is not committed" >&2; status=1; }
done
[ $status -eq 0 ] && echo "check_assets_current: $(ls "$tmp" | wc -l) files as generated"
exit $status
