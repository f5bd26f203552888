#include "scene_path.h"

#include <filesystem>

namespace pace::cli {

std::string resolve_scene_path(const std::string& given) {
  if (!given.empty()) return given;
  const std::filesystem::path local = "scenes/preview.json";
  if (std::filesystem::exists(local)) return local.string();
  return (std::filesystem::path(PACE_SCENES_DIR) / "preview.json").string();
}

}  // namespace pace::cli
