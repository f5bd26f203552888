// The JSON text checks the glTF and scene readers share (pace/base/json_text.h), on texts whose
// places are counted by hand.
#include <catch2/catch.hpp>

#include <string_view>
#include <variant>

#include "pace/base/json_text.h"

using pace::base::first_too_deep;
using pace::base::JsonParseFailure;
using pace::base::parse_json_text;
using pace::base::place_in_text;

TEST_CASE("place_in_text: 1-based line and byte column") {
  constexpr std::string_view text = "ab\ncd\n\ne";
  CHECK(place_in_text(text, 0).line == 1);
  CHECK(place_in_text(text, 0).column == 1);
  CHECK(place_in_text(text, 4).line == 2);  // 'd'
  CHECK(place_in_text(text, 4).column == 2);
  CHECK(place_in_text(text, 7).line == 4);  // 'e', after an empty line
  CHECK(place_in_text(text, 7).column == 1);
  CHECK(place_in_text(text, 99).line == 4);  // past the end: the end
  CHECK(place_in_text(text, 99).column == 2);
}

TEST_CASE("first_too_deep: the bracket that opens one level too many, strings aside") {
  CHECK(first_too_deep("[[]]", 2) == std::nullopt);
  CHECK(first_too_deep("[[[]]]", 2) == std::optional<std::size_t>(2));
  CHECK(first_too_deep(R"({"a": [{"b": 1}]})", 2) == std::optional<std::size_t>(7));
  CHECK(first_too_deep(R"(["[[[[", "{{"])", 1) == std::nullopt);
  CHECK(first_too_deep(R"(["\"[[["])", 1) == std::nullopt);  // an escaped quote does not end the string
  CHECK(first_too_deep(R"([[], [], [[]]])", 2) == std::optional<std::size_t>(10));  // depth falls back
}

TEST_CASE("parse_json_text: the value, or where and why not") {
  const auto parsed = parse_json_text(R"({"a": [1, 2]})");
  REQUIRE(std::holds_alternative<nlohmann::json>(parsed));
  CHECK(std::get<nlohmann::json>(parsed)["a"][1] == 2);

  const auto syntax = parse_json_text(R"({"a" 1})");  // the 1 at offset 5 where ':' belongs
  REQUIRE(std::holds_alternative<JsonParseFailure>(syntax));
  const JsonParseFailure& failure = std::get<JsonParseFailure>(syntax);
  CHECK(failure.kind == JsonParseFailure::Kind::syntax);
  CHECK(failure.offset == std::optional<std::size_t>(5));
  CHECK(failure.what.rfind("[json.exception.parse_error.", 0) == 0);
  CHECK(failure.reason.rfind("parse error at line 1, column 6", 0) == 0);

  const auto huge = parse_json_text("[0, 1e400]");
  REQUIRE(std::holds_alternative<JsonParseFailure>(huge));
  CHECK(std::get<JsonParseFailure>(huge).kind == JsonParseFailure::Kind::number_out_of_range);
  CHECK(std::get<JsonParseFailure>(huge).offset == std::optional<std::size_t>(4));
}
