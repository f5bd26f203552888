#include "pace/base/json_text.h"

#include <utility>

namespace pace::base {
namespace {

// nlohmann's what() without its "[json.exception.<kind>.<id>] " prefix.
std::string without_prefix(const std::string& what) {
  const std::size_t bracket = what.find("] ");
  return bracket == std::string::npos ? what : what.substr(bracket + 2);
}

}  // namespace

TextPlace place_in_text(std::string_view text, std::size_t offset) noexcept {
  TextPlace where{1, 1};
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++where.line;
      where.column = 1;
    } else {
      ++where.column;
    }
  }
  return where;
}

std::optional<std::size_t> first_too_deep(std::string_view text, int max_depth) noexcept {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::nullopt;
}

std::variant<nlohmann::json, JsonParseFailure> parse_json_text(std::string_view text) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character.
    return JsonParseFailure{JsonParseFailure::Kind::syntax, e.byte > 0 ? e.byte - 1 : 0, e.what(),
                            without_prefix(e.what())};
  } catch (const nlohmann::json::exception& e) {
    // A number too large for a double ("1e400"): nlohmann names the literal but not its place.
    JsonParseFailure failure{JsonParseFailure::Kind::number_out_of_range, std::nullopt, e.what(),
                             without_prefix(e.what())};
    const std::size_t quote = failure.reason.find('\'');
    if (quote != std::string::npos) {
      const std::string literal = failure.reason.substr(quote + 1, failure.reason.find('\'', quote + 1) - quote - 1);
      const std::size_t at = text.find(literal);
      if (!literal.empty() && at != std::string_view::npos) failure.offset = at;
    }
    return failure;
  }
}

}  // namespace pace::base
