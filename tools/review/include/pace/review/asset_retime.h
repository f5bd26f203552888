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

// GET /api/timing/NAME of a served asset: {"object", "timing": null, "length", "frames", "fraction"
// (s/L per frame, as pace speed measures the node), "knots" (the conversion of timing_knots.h),
// "asset": true}; 404 for a name that is no animated node.
EditAnswer asset_node_timing(const std::filesystem::path& asset, const scene::AssetOptions& options,
                             const std::string& name);

// Answers one POST /api/retime (with an optional "frames": [A, B], the frames retimed): 200 {"ok", "output", "node",
// "before", "after"}, 400 for a bad request (naming the key), 409 for an existing output without "overwrite".
EditAnswer retime_asset(const std::filesystem::path& asset, const scene::AssetOptions& options,
                        const std::string& body);

}  // namespace pace::review
