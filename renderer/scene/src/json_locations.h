#pragma once
// Where each value of a JSON text starts, by JSON pointer, so that errors found after parsing
// (a negative radius, an unknown key) can still say line:column. nlohmann_json reports
// positions only for syntax errors.

#include <cstddef>
#include <string>
#include <string_view>
#include <unordered_map>

#include "pace/scene/scene_error.h"

namespace pace::scene {

class JsonLocations {
 public:
  JsonLocations() = default;
  // `text` must already have parsed as JSON; the scan is iterative, so nesting depth costs no stack.
  explicit JsonLocations(std::string_view text);

  // The start of the value at `pointer` ("" is the root); {0, 0} when unknown.
  SourceLocation find(const std::string& pointer) const;

  // 1-based line and column of a byte offset into the text.
  static SourceLocation at_offset(std::string_view text, std::size_t offset) noexcept;

 private:
  std::unordered_map<std::string, SourceLocation> starts_;
};

// Escapes a key for use in a JSON pointer (RFC 6901: '~' → "~0", '/' → "~1").
std::string escape_pointer_token(std::string_view key);

}  // namespace pace::scene
