#include "pace/base/running_executable.h"

#include <stdexcept>
#include <system_error>

#include <fmt/core.h>

namespace pace::base {

std::filesystem::path running_executable() {
  std::error_code error;
  std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error(fmt::format("cannot find the pace executable: {}", error.message()));
  return executable;
}

}  // namespace pace::base
