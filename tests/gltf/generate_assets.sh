#!/usr/bin/env bash
# Regenerates every glTF test asset in tests/gltf/assets/ from its generator in generators/ and
# checks each with the Khronos glTF Validator (0 errors). Needs Node (tests/js installed by
# tools/js_setup.sh, which this runs) and Blender 3.4 (blender_rig.glb). Output is deterministic:
# run it, then `git status tests/gltf/assets` shows what a generator change did.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
assets=$here/assets
generators=$here/generators
bash "$here/../../tools/js_setup.sh" >/dev/null

node "$generators/samplers.mjs" "$assets/samplers.glb"
node "$generators/hierarchy.mjs" "$assets/hierarchy.glb"
node "$generators/skin.mjs" "$assets/skin.glb"
node "$generators/morph.mjs" "$assets/morph.gltf"        # writes morph.bin beside it
node "$generators/textured.mjs" "$assets/textured.gltf"  # data: URIs only
blender -b --factory-startup --python "$generators/blender_rig.py" -- "$assets/blender_rig.glb" >/dev/null

node "$here/../js/gltf_validate.mjs" "$assets"/*.glb "$assets"/*.gltf
du -cb "$assets"/*.glb "$assets"/*.gltf "$assets"/*.bin | tail -1 | awk '{print "assets: " $1 " bytes"}'
