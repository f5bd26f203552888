#include "pace/scene/scene_error.h"

#include <fmt/core.h>

namespace pace::scene {
namespace {

std::string format_message(const std::string& file, const std::string& pointer, SourceLocation where,
                           const std::string& what) {
  std::string message = file;
  if (where.line > 0) message += fmt::format(":{}:{}", where.line, where.column);
  message += ": ";
  if (!pointer.empty()) message += pointer + ": ";
  return message + what;
}

}  // namespace

SceneError::SceneError(std::string file, std::string pointer, SourceLocation where, std::string what)
    : base::InputError(format_message(file, pointer, where, what)),
      file_(std::move(file)),
      pointer_(std::move(pointer)),
      where_(where),
      what_(std::move(what)) {}

}  // namespace pace::scene
