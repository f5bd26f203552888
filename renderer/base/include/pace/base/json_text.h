#pragma once
// The checks of a JSON text that the glTF reader and the scene reader share, before and while it
// is parsed: nesting too deep for the readers' stacks, the place of a syntax error or of a number
// beyond a double, and line:column of a byte offset. Each reader words its own message from these.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include <nlohmann/json.hpp>

namespace pace::base {

// 1-based line and column (in bytes) of a place in a text; 0 when unknown.
struct TextPlace {
  int line = 0;
  int column = 0;
};

// The place of byte `offset` of `text` (its end for an offset past it).
[[nodiscard]] TextPlace place_in_text(std::string_view text, std::size_t offset) noexcept;

// The offset of the first '[' or '{' (outside strings) that opens a level deeper than `max_depth`.
[[nodiscard]] std::optional<std::size_t> first_too_deep(std::string_view text, int max_depth) noexcept;

// Why a JSON text did not parse.
struct JsonParseFailure {
  enum class Kind { syntax, number_out_of_range };
  Kind kind = Kind::syntax;
  // syntax: the offending character; number_out_of_range: where the literal nlohmann names starts,
  // when it names one that is in the text.
  std::optional<std::size_t> offset;
  std::string what;    // nlohmann's exception text, whole ("[json.exception.<kind>.<id>] ...")
  std::string reason;  // the same without its "[json.exception.<kind>.<id>] " prefix
};

// The parsed text, or why it is not JSON.
[[nodiscard]] std::variant<nlohmann::json, JsonParseFailure> parse_json_text(std::string_view text);

}  // namespace pace::base
