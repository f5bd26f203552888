#pragma once
// POST /api/retime of `pace serve asset.glb`: a retimed copy of the served glTF asset, written by
// pace retime's engine (export/gltf_retime.h), beside the asset. The request
// {"node": NAME, "timing": <a scene-format distance timing>, "output": FILE, "overwrite": false}
// names a plain file in the asset's folder (no other directory), never the input itself; an
// existing file is replaced only with "overwrite": true. The answer holds the node's length, mean
// step and cv before and after, measured as pace speed measures them.

#include <filesystem>
#include <string>

#include "pace/export/gltf_retime.h"
#include "pace/review/timing_editor.h"
#include "pace/scene/asset_scene.h"

namespace pace::review {

// A scene-format distance timing ({"type": "constant-speed" | "ease-in-out" | "distance-time" |
// "parametric", ...}) as pace retime takes it. Throws base::InputError naming the JSON pointer
// under /timing.
exporter::RetimeTiming retime_timing_from_json(const nlohmann::json& timing);

// Answers one POST /api/retime: 200 {"ok", "output", "node", "before", "after"}, 400 for a bad
// request (naming the key), 409 for an existing output without "overwrite".
EditAnswer retime_asset(const std::filesystem::path& asset, const scene::AssetOptions& options,
                        const std::string& body);

}  // namespace pace::review
