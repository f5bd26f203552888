#pragma once
// The executable this process runs, by absolute path (Linux: /proc/self/exe). The farm's tasks run
// the same build by it, and the default scene and the tool module are found beside it.

#include <filesystem>

namespace pace::base {

// Throws std::runtime_error ("cannot find the pace executable: ...") where the path cannot be read.
[[nodiscard]] std::filesystem::path running_executable();

}  // namespace pace::base
