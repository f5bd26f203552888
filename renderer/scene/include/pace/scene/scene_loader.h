#pragma once
#include <string>

#include "pace/scene/scene.h"

namespace pace::render {

// Reads a scene file (JSON, documented in docs/scene-format.md). Every problem — a syntax error,
// a wrong type, a missing or unknown key, a bad value, a missing mesh file, a parent cycle — is a
// SceneError naming the file, the JSON pointer and (where known) line:column. Mesh files are only
// checked for existence here; build_prototypes() loads them.
Scene load_scene(const std::string& path);

// The same, from text already in memory; `file` names it in messages and resolves mesh paths.
Scene parse_scene(const std::string& text, const std::string& file);

}  // namespace pace::render
