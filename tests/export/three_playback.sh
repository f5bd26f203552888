#!/usr/bin/env bash
# three.js (GLTFLoader + AnimationMixer, tests/js/gltf_sample.mjs) plays an exported scene: the
# world position and rotation of every node of the source scene (animated or not, so that a dropped
# channel shows) at every frame is pace's own (pace_world_motion), to
# 1e-5 of the extent and 1e-5 rad, and morph weights to 1e-5. Scenes: the crane (hierarchy, pivots,
# moving camera), the preview, scenes/gltf_assets.json (two placed assets: a turntable, a skinned
# limb under a scaled object), tests/export/scenes/two_limbs.json (limb.glb placed twice, once on
# a moving, turning, scaled object with a pivot) and two assets exported alone: hierarchy.glb (two
# animations at once, a `matrix` node, scale through the chain) and morph.gltf (STEP, LINEAR and
# CUBICSPLINE weights).
# Exit 77 (skipped) while the tree has no tests/js/gltf_sample.mjs.
#   three_playback.sh PACE PACE_WORLD_MOTION SOURCE_DIR
set -euo pipefail
pace=$1
world_motion=$2
source_dir=$3
sampler=$source_dir/tests/js/gltf_sample.mjs
[ -f "$sampler" ] || { echo "tests/js/gltf_sample.mjs not in this tree: skipped"; exit 77; }
source "$source_dir/tests/cli/cli_test_lib.sh"
for scene in "$source_dir"/scenes/{crane,preview,gltf_assets}.json "$source_dir"/tests/export/scenes/two_limbs.json \
  "$source_dir"/tests/gltf/assets/{hierarchy.glb,morph.gltf}; do
  name=$(basename "${scene%.*}")
  check "export $name" "$pace" export "$scene" -o "$work/$name.glb" --quiet
  "$world_motion" "$scene" > "$work/$name.pace.json"
  node "$sampler" "$work/$name.glb" --fps 24 --all-nodes > "$work/$name.three.json"
  check "three.js plays $name as pace moves it" node "$source_dir/tests/export/compare_three_export.mjs" \
    "$work/$name.three.json" "$work/$name.pace.json" 1e-5
done
# An asset's timing as pace export is told it: one animation of two, at 30 fps (frame n is t = n / 30).
asset=$source_dir/tests/gltf/assets/hierarchy.glb
options=(--animation limb --fps 30)
check "export hierarchy ${options[*]}" "$pace" export "$asset" "${options[@]}" -o "$work/limb30.glb" --quiet
"$world_motion" "$asset" "${options[@]}" > "$work/limb30.pace.json"
node "$sampler" "$work/limb30.glb" --fps 30 --all-nodes > "$work/limb30.three.json"
check "three.js plays hierarchy ${options[*]} as pace moves it" \
  node "$source_dir/tests/export/compare_three_export.mjs" "$work/limb30.three.json" "$work/limb30.pace.json" 1e-5
finish
