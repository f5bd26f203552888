#pragma once
// Which scene file a command reads when none is given: the default preview, scenes/preview.json.

#include <string>

namespace pace::sequence {

struct ScenePath {
  std::string file;   // where to read it
  std::string label;  // how to name it in messages and file metadata: as the user gave it
};

// `given` when not empty. Otherwise the default preview scene, looked up first in the working
// directory (scenes/preview.json), then beside the executable in <prefix>/share/pace/scenes/ —
// where `cmake --install` puts it, and where the build tree links the source scenes — so no
// path is built into the binary. Its label is then "scenes/preview.json".
ScenePath resolve_scene_path(const std::string& given);

// The folder of scenes that ships with pace (share/pace/scenes beside the executable), or empty
// when there is none.
std::string installed_scenes_directory();

}  // namespace pace::sequence
