#pragma once
// Declarative reading of a JSON scene: every read names its JSON pointer, so every error
// can say where it is. An object reader remembers which keys it was asked for; finish()
// rejects the rest with a "did you mean" suggestion.

#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "json_locations.h"
#include "pace/base/closest_match.h"
#include "pace/scene/scene_error.h"

namespace pace::scene {

// The parsed text of one file and where its values start.
class JsonDocument {
 public:
  // Parses `text` (the contents of `file`); a syntax error becomes a SceneError with line:column.
  JsonDocument(std::string file, std::string text);

  const std::string& file() const noexcept { return file_; }
  const nlohmann::json& root() const noexcept { return root_; }
  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const;

 private:
  std::string file_;
  nlohmann::json root_;
  JsonLocations locations_;
};

// One value of a document, with its pointer.
class JsonValue {
 public:
  JsonValue(const JsonDocument& document, const nlohmann::json& value, std::string pointer)
      : document_(&document), value_(&value), pointer_(std::move(pointer)) {}

  const nlohmann::json& json() const noexcept { return *value_; }
  const std::string& pointer() const noexcept { return pointer_; }
  const JsonDocument& document() const noexcept { return *document_; }
  [[noreturn]] void fail(const std::string& what) const { document_->fail(pointer_, what); }

  bool is_number() const noexcept { return value_->is_number(); }
  bool is_string() const noexcept { return value_->is_string(); }
  bool is_array() const noexcept { return value_->is_array(); }
  bool is_object() const noexcept { return value_->is_object(); }

  double number() const;                            // finite
  double number_in(double low, double high) const;  // finite, in [low, high]
  double positive_number() const;                   // finite, > 0
  int integer_in(int low, int high) const;          // a whole number in [low, high]
  bool boolean() const;
  std::string string() const;
  // One of `choices`; otherwise an error listing them (with a suggestion).
  std::string choice(const std::vector<std::string>& choices) const;
  glm::dvec3 vec3() const;   // [x, y, z], finite
  glm::dvec2 vec2() const;   // [x, y], finite
  glm::dvec3 color() const;  // [r, g, b], finite, each ≥ 0

  // Arrays: the elements, with their pointers. `min_size` is checked.
  std::vector<JsonValue> elements(std::size_t min_size = 0) const;
  JsonValue element(std::size_t index) const;

 private:
  const JsonDocument* document_;
  const nlohmann::json* value_;
  std::string pointer_;
};

// Reads the keys of one JSON object; finish() rejects keys nobody asked for.
class JsonObject {
 public:
  explicit JsonObject(const JsonValue& value);  // an error unless `value` is an object

  const JsonValue& value() const noexcept { return value_; }
  bool has(const std::string& key);  // also marks `key` as known
  std::optional<JsonValue> optional(const std::string& key);
  JsonValue required(const std::string& key);

  double number_or(const std::string& key, double fallback);
  std::string string_or(const std::string& key, const std::string& fallback);
  std::string choice_or(const std::string& key, const std::vector<std::string>& choices, const std::string& fallback);

  // Every key must have been asked for; an unknown one is an error naming the nearest known key.
  void finish() const;

 private:
  JsonValue value_;
  std::set<std::string> known_;
};

}  // namespace pace::scene
