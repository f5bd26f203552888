#!/usr/bin/env bash
# Regenerates every glTF test asset from its generator in generators/ and checks each with the
# Khronos glTF Validator (0 errors): generate_assets.sh [OUT_DIR] (default: tests/gltf/assets/).
# Needs Node (tests/js installed by scripts/js_setup.sh, which this runs) and Blender 3.4
# (blender_rig.glb). Output is deterministic: after a generator change, `git status tests/gltf/assets`
# shows what it did; check_assets_current.sh (a ctest) fails when the committed files differ.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
assets=${1:-$here/assets}
generators=$here/generators
mkdir -p "$assets"
bash "$here/../../scripts/js_setup.sh" >/dev/null

node "$generators/samplers.mjs" "$assets/samplers.glb"
node "$generators/hierarchy.mjs" "$assets/hierarchy.glb"
node "$generators/skin.mjs" "$assets/skin.glb"
node "$generators/morph.mjs" "$assets/morph.gltf"        # writes morph.bin beside it
node "$generators/textured.mjs" "$assets/textured.gltf"  # data: URIs only
node "$generators/retime.mjs" "$assets/retime.glb"
node "$generators/shared_sampler.mjs" "$assets/shared_sampler.glb"
node "$generators/world_rig.mjs" "$assets/world_rig.glb"
bash "$here/../blender/blender.sh" --python "$generators/blender_rig.py" -- "$assets/blender_rig.glb" >/dev/null

node "$here/../js/gltf_validate.mjs" "$assets"/*.glb "$assets"/*.gltf
du -cb "$assets"/*.glb "$assets"/*.gltf "$assets"/*.bin | tail -1 | awk '{print "assets: " $1 " bytes"}'
