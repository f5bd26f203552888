#!/usr/bin/env bash
# Checks that two pace executables write the same files: every scene in scenes/ and every glTF
# asset in tests/gltf/assets/, frames 1, 12 and 24, rendered by both as PNG, EXR (zip), and EXR
# with every pass (--aov depth,normal,motion,cryptomatte); the default preview also through each
# EXR compression (the lossless ones with passes too). Each pair of files must be byte-identical (cmp); where one is not, `idiff
# -fail 0` says whether its pixels still are, and `exrheader` which header lines differ.
#
# Written for the move from OpenImageIO's writers to OpenEXR and libpng directly (issue 25):
# REFERENCE is a build from before it.
#
# Usage: scripts/compare_image_writers.sh REFERENCE_PACE NEW_PACE [OUT_DIR]
# Exit status: 0 when every file is identical, 1 when any differs, 2 on bad usage.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [[ $# -lt 2 || ! -x $1 || ! -x $2 ]]; then
  echo "usage: $0 REFERENCE_PACE NEW_PACE [OUT_DIR] (both executable)" >&2
  exit 2
fi
reference=$1
new=$2
out=${3:-$(mktemp -d)}
frames=1,12,24
compared=0
differ=0

# render_both NAME SCENE PATTERN_EXTENSION [pace render options...]
render_both() {
  local name=$1 scene=$2 extension=$3
  shift 3
  local side
  for side in reference new; do
    local pace=$reference
    [[ $side == new ]] && pace=$new
    mkdir -p "$out/$side"
    (cd "$root" && "$pace" render "$scene" --frames "$frames" --quiet -o "$out/$side/$name.####.$extension" "$@")
  done
  local file
  for file in "$out/reference/$name".*."$extension"; do
    local other=$out/new/${file##*/}
    compared=$((compared + 1))
    if ! cmp -s "$file" "$other"; then
      differ=$((differ + 1))
      echo "DIFFERS: ${file##*/}"
      if [[ $extension == exr ]]; then
        idiff -fail 0 "$file" "$other" | tail -n 1 || true
        diff <(exrheader "$file" | tail -n +3) <(exrheader "$other" | tail -n +3) || true
      fi
    fi
  done
}

cd "$root"
for scene in scenes/*.json tests/gltf/assets/*.glb tests/gltf/assets/*.gltf; do
  name=$(basename "${scene%.*}")
  render_both "$name" "$scene" png
  render_both "$name" "$scene" exr
  render_both "$name.aov" "$scene" exr --aov depth,normal,motion,cryptomatte
done
for compression in none zips piz rle pxr24 b44 dwaa; do
  render_both "preview.$compression" scenes/preview.json exr --exr-compression "$compression"
done
for compression in none zips piz rle; do  # the lossless ones: passes refuse the others
  render_both "preview.aov.$compression" scenes/preview.json exr --exr-compression "$compression" --aov depth,motion
done

echo "$compared files compared, $differ differ (in $out)"
[[ $differ -eq 0 ]]
