#include "pace/scene/scene_files.h"

#include <algorithm>

namespace pace::scene {

std::vector<std::string> scene_input_files(const Scene& scene) {
  std::vector<std::string> files;
  const auto add = [&files](const std::string& file) {
    if (!file.empty() && std::find(files.begin(), files.end(), file) == files.end()) files.push_back(file);
  };
  add(scene.file);
  for (const SceneObject& object : scene.objects)
    if (object.shape.kind == ShapeSpec::Kind::mesh) add(object.shape.mesh_file);
  return files;
}

}  // namespace pace::scene
