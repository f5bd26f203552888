#!/usr/bin/env bash
# Checks that two pace executables write the same images: every scene in scenes/ and every glTF
# asset in tests/gltf/assets/, frames 1, 12 and 24, rendered by both as PNG, EXR (zip), and EXR
# with every pass (--aov depth,normal,motion,cryptomatte); the default preview also through each
# EXR compression (the lossless ones with passes too).
#
# Each pair of files is compared byte for byte (cmp) first. Bytes may differ by design: a writer's
# deflate engine or its chunk packing changes the compressed bytes, not the image (zip and zips EXRs
# since e54b0cb, PNG and zip EXRs again with a new deflate engine). So where the bytes differ that
# is reported as information, and the pair is then judged by what a reader sees:
#   - pixels: `idiff -fail 0 -failpercent 0 -warn 0` (every channel, every pixel, exactly);
#   - channels and header attributes: `oiiotool --info -v` (channel names and types, every
#     attribute OpenImageIO reads, PNG's text chunks included) and, for EXR, `exrheader` (every
#     attribute of the OpenEXR header with its type: compression, windows, line order, ...).
#     Both run in the file's folder, so the two sides' listings name the same file. Neither tool
#     prints chunk offsets or file sizes, the only header facts that follow the compressed bytes,
#     so nothing is left out: every line they print must match.
#
# Usage: scripts/compare_image_writers.sh REFERENCE_PACE NEW_PACE [OUT_DIR]
# Prints one line per file whose bytes differ ("bytes differ, pixels and header match" or what does
# not match), then the counts. Exit status: 0 when every file's pixels, channels and header match
# (bytes may differ), 1 when any does not or a file is missing on one side, 2 on bad usage.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [[ $# -lt 2 || ! -x $1 || ! -x $2 ]]; then
  echo "usage: $0 REFERENCE_PACE NEW_PACE [OUT_DIR] (both executable)" >&2
  exit 2
fi
for tool in idiff oiiotool exrheader; do
  if ! command -v "$tool" >/dev/null; then
    echo "$0: needs $tool (bash scripts/setup.sh --test installs it)" >&2
    exit 2
  fi
done
reference=$1
new=$2
out=${3:-$(mktemp -d)}
frames=1,12,24
compared=0
same_bytes=0
bytes_only=0
mismatched=0

# header FILE: what a reader sees of FILE's channels and header, naming the file by its name alone.
header() {
  (
    cd "$(dirname "$1")"
    local name=${1##*/}
    oiiotool --info -v "$name"
    if [[ $name == *.exr ]]; then exrheader "$name"; fi
  )
}

# compare_pair REFERENCE_FILE NEW_FILE: counts the pair and prints a line unless the bytes match.
compare_pair() {
  local file=$1 other=$2 name=${1##*/}
  compared=$((compared + 1))
  if [[ ! -f $other ]]; then
    mismatched=$((mismatched + 1))
    echo "MISSING in the new build's output: $name"
    return
  fi
  if cmp -s "$file" "$other"; then
    same_bytes=$((same_bytes + 1))
    return
  fi
  local problems=() pixels headers
  if ! pixels=$(idiff -fail 0 -failpercent 0 -warn 0 "$file" "$other" 2>&1); then
    problems+=("pixels differ: $(tail -n 1 <<<"$pixels")")
  fi
  if ! headers=$(diff <(header "$file") <(header "$other")); then
    problems+=("header differs:"$'\n'"$headers")
  fi
  if [[ ${#problems[@]} -eq 0 ]]; then
    bytes_only=$((bytes_only + 1))
    echo "bytes differ, pixels and header match: $name"
  else
    mismatched=$((mismatched + 1))
    echo "DIFFERS: $name"
    printf '  %s\n' "${problems[@]}"
  fi
}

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
    compare_pair "$file" "$out/new/${file##*/}"
  done
  for file in "$out/new/$name".*."$extension"; do
    if [[ ! -f $out/reference/${file##*/} ]]; then
      compared=$((compared + 1))
      mismatched=$((mismatched + 1))
      echo "MISSING in the reference build's output: ${file##*/}"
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

echo "$compared files compared: $same_bytes byte-identical, $bytes_only differ in bytes only" \
  "(pixels, channels and header match), $mismatched differ in pixels or header or are missing (in $out)"
[[ $mismatched -eq 0 ]]
