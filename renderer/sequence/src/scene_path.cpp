#include "pace/sequence/scene_path.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "pace/base/running_executable.h"

namespace pace::sequence {
namespace fs = std::filesystem;
namespace {

constexpr const char* default_scene = "preview.json";

}  // namespace

std::string installed_scenes_directory() {
  fs::path executable;
  try {
    executable = base::running_executable();
  } catch (const std::runtime_error&) {
    return {};  // no default scene beside the executable: the caller falls back to scenes/
  }
  std::error_code error;
  // <prefix>/bin/pace and <build>/tools/pace both find <prefix or build>/share/pace/scenes.
  const fs::path scenes = executable.parent_path().parent_path() / "share" / "pace" / "scenes";
  return fs::is_directory(scenes, error) ? scenes.string() : std::string{};
}

ScenePath resolve_scene_path(const std::string& given) {
  if (!given.empty()) return {given, given};
  const std::string label = std::string("scenes/") + default_scene;
  if (fs::exists(label)) return {label, label};
  const std::string shipped = installed_scenes_directory();
  if (!shipped.empty()) return {(fs::path(shipped) / default_scene).string(), label};
  return {label, label};  // not found anywhere: the loader names it in its error
}

}  // namespace pace::sequence
