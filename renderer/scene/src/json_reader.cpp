#include "json_reader.h"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "pace/base/json_text.h"
#include "pace/scene/scene_limits.h"

namespace pace::scene {
namespace {

using scene_limits::max_nesting_depth;
using scene_limits::max_number_magnitude;
using scene_limits::min_number_magnitude;

std::string type_name(const nlohmann::json& value) {
  if (value.is_number()) return "a number";
  if (value.is_string()) return fmt::format("the string \"{}\"", value.get<std::string>());
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_null()) return "null";
  if (value.is_array()) return fmt::format("an array of {}", value.size());
  return "an object";
}

}  // namespace

JsonDocument::JsonDocument(std::string file, std::string text) : file_(std::move(file)) {
  if (const auto too_deep = base::first_too_deep(text, max_nesting_depth)) {
    throw SceneError(file_, "", JsonLocations::at_offset(text, *too_deep),
                     fmt::format("nesting deeper than {} levels; expected a scene file", max_nesting_depth));
  }
  auto parsed = base::parse_json_text(text);
  if (const auto* failure = std::get_if<base::JsonParseFailure>(&parsed)) {
    if (failure->kind == base::JsonParseFailure::Kind::syntax) {
      std::string reason = failure->what;
      const auto colon = reason.find("syntax error");
      if (colon != std::string::npos) reason = reason.substr(colon);
      throw SceneError(file_, "", JsonLocations::at_offset(text, *failure->offset), "invalid JSON: " + reason);
    }
    const SourceLocation where = failure->offset ? JsonLocations::at_offset(text, *failure->offset) : SourceLocation{};
    throw SceneError(file_, "", where, "invalid JSON: " + failure->reason + "; expected a finite number");
  }
  root_ = std::move(std::get<nlohmann::json>(parsed));
  locations_ = JsonLocations(text);
}

void JsonDocument::fail(const std::string& pointer, const std::string& what) const {
  throw SceneError(file_, pointer.empty() ? "/" : pointer, locations_.find(pointer), what);
}

double JsonValue::number() const {
  if (!value_->is_number()) fail("expected a number, got " + type_name(*value_));
  const double x = value_->get<double>();
  if (!std::isfinite(x)) fail("expected a finite number");
  // Scenes are measured in scene units, frames and degrees: other magnitudes are mistakes.
  if (std::abs(x) > max_number_magnitude || (x != 0 && std::abs(x) < min_number_magnitude)) {
    fail(fmt::format("expected a number of magnitude from {:g} to {:g} (or 0), got {:g}", min_number_magnitude,
                     max_number_magnitude, x));
  }
  return x;
}

double JsonValue::number_in(double low, double high) const {
  const double x = number();
  if (x < low || x > high) fail(fmt::format("expected a number from {} to {}, got {}", low, high, x));
  return x;
}

double JsonValue::positive_number() const {
  const double x = number();
  if (!(x > 0)) fail(fmt::format("expected a positive number, got {}", x));
  return x;
}

int JsonValue::integer_in(int low, int high) const {
  const double x = number();
  if (x != std::floor(x)) fail(fmt::format("expected a whole number, got {}", x));
  if (x < low || x > high) fail(fmt::format("expected a whole number from {} to {}, got {}", low, high, x));
  return static_cast<int>(x);
}

bool JsonValue::boolean() const {
  if (!value_->is_boolean()) fail("expected true or false, got " + type_name(*value_));
  return value_->get<bool>();
}

std::string JsonValue::string() const {
  if (!value_->is_string()) fail("expected a string, got " + type_name(*value_));
  return value_->get<std::string>();
}

std::string JsonValue::choice(const std::vector<std::string>& choices) const {
  const std::string word = string();
  if (std::find(choices.begin(), choices.end(), word) != choices.end()) return word;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  const auto suggestion = base::closest_match(word, choices);
  fail(fmt::format("unknown value \"{}\"{}; expected one of: {}", word,
                   suggestion ? fmt::format(" (did you mean \"{}\"?)", *suggestion) : "", list));
}

std::vector<JsonValue> JsonValue::elements(std::size_t min_size) const {
  if (!value_->is_array()) fail("expected an array, got " + type_name(*value_));
  if (value_->size() < min_size) {
    fail(fmt::format("expected an array of at least {} element{}, got {}", min_size, min_size == 1 ? "" : "s",
                     value_->size()));
  }
  std::vector<JsonValue> result;
  result.reserve(value_->size());
  for (std::size_t i = 0; i < value_->size(); ++i) result.push_back(element(i));
  return result;
}

JsonValue JsonValue::element(std::size_t index) const {
  return JsonValue(*document_, (*value_)[index], pointer_ + "/" + std::to_string(index));
}

glm::dvec3 JsonValue::vec3() const {
  if (!value_->is_array() || value_->size() != 3) fail("expected [x, y, z], got " + type_name(*value_));
  return {element(0).number(), element(1).number(), element(2).number()};
}

glm::dvec2 JsonValue::vec2() const {
  if (!value_->is_array() || value_->size() != 2) fail("expected [x, y], got " + type_name(*value_));
  return {element(0).number(), element(1).number()};
}

glm::dvec3 JsonValue::color() const {
  if (!value_->is_array() || value_->size() != 3) fail("expected a colour [r, g, b], got " + type_name(*value_));
  glm::dvec3 rgb;
  for (int i = 0; i < 3; ++i) {
    const JsonValue channel = element(static_cast<std::size_t>(i));
    rgb[i] = channel.number();
    if (rgb[i] < 0) channel.fail(fmt::format("expected a colour component ≥ 0, got {}", rgb[i]));
  }
  return rgb;
}

JsonObject::JsonObject(const JsonValue& value) : value_(value) {
  if (!value.is_object()) value.fail("expected an object, got " + type_name(value.json()));
}

bool JsonObject::has(const std::string& key) {
  known_.insert(key);
  return value_.json().contains(key);
}

std::optional<JsonValue> JsonObject::optional(const std::string& key) {
  if (!has(key)) return std::nullopt;
  return JsonValue(value_.document(), value_.json()[key], value_.pointer() + "/" + escape_pointer_token(key));
}

JsonValue JsonObject::required(const std::string& key) {
  auto v = optional(key);
  if (!v) value_.fail(fmt::format("missing required key \"{}\"", key));
  return *v;
}

double JsonObject::number_or(const std::string& key, double fallback) {
  const auto v = optional(key);
  return v ? v->number() : fallback;
}

std::string JsonObject::string_or(const std::string& key, const std::string& fallback) {
  const auto v = optional(key);
  return v ? v->string() : fallback;
}

std::string JsonObject::choice_or(const std::string& key, const std::vector<std::string>& choices,
                                  const std::string& fallback) {
  const auto v = optional(key);
  return v ? v->choice(choices) : fallback;
}

void JsonObject::finish() const {
  const std::vector<std::string> known(known_.begin(), known_.end());
  for (const auto& [key, unused] : value_.json().items()) {
    if (known_.count(key)) continue;
    const auto suggestion = base::closest_match(key, known);
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    value_.document().fail(value_.pointer() + "/" + escape_pointer_token(key),
                           fmt::format("unknown key \"{}\"{}; expected one of: {}", key,
                                       suggestion ? fmt::format(" (did you mean \"{}\"?)", *suggestion) : "", list));
  }
}

}  // namespace pace::scene
