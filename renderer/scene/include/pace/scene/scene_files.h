#pragma once
// The files a loaded scene is made of, for whoever follows them as they change (`pace serve`).

#include <string>
#include <vector>

#include "pace/scene/scene.h"

namespace pace::scene {

// The scene file itself, then every file it names (meshes, resolved as the loader resolved them),
// each once, in the order of first mention.
std::vector<std::string> scene_input_files(const Scene& scene);

}  // namespace pace::scene
