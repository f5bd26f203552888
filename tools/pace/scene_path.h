#pragma once
#include <string>

namespace pace::cli {

// The scene file to use: `given` if not empty; otherwise the default preview scene,
// scenes/preview.json, looked up in the working directory and then in pace's source tree.
std::string resolve_scene_path(const std::string& given);

}  // namespace pace::cli
