#pragma once
#include <string>

#include "pace/scene/asset_scene.h"
#include "pace/scene/scene.h"

namespace pace::scene {

// Reads a scene: a glTF asset when the extension is .gltf or .glb (docs/gltf.md, with `asset`'s
// camera, animation and frame rate), else a scene file (JSON, documented in docs/scene-format.md).
// Every problem in a scene file — a syntax error, a wrong type, a missing or unknown key, a bad
// value, a missing mesh file, a parent cycle, a bad asset it places — is a SceneError naming the
// file, the JSON pointer and (where known) line:column; in an asset a gltf::AssetError naming the
// file and the JSON pointer. OBJ mesh files are only checked for existence here; build_prototypes()
// loads them. Asset options given for a scene file are an InputError.
Scene load_scene(const std::string& path, const AssetOptions& asset = {});

// The same, from text already in memory; `file` names it in messages and resolves mesh paths.
Scene parse_scene(const std::string& text, const std::string& file);

}  // namespace pace::scene
