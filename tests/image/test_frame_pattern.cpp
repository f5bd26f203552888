#include <stdexcept>
#include <string>

#include <catch2/catch.hpp>

#include "pace/image/frame_pattern.h"

using pace::image::expand_frame_pattern;
using pace::image::has_frame_placeholder;

TEST_CASE("frame patterns expand hash, at-sign and printf placeholders", "[frame_pattern]") {
  struct Row {
    const char* pattern;
    int frame;
    const char* expected;
  };
  const Row table[] = {
      {"out/frame.####.exr", 1, "out/frame.0001.exr"},
      {"out/frame.#.exr", 1, "out/frame.0001.exr"},  // a lone '#' means four digits
      {"f##.png", 7, "f07.png"},
      {"f######.exr", 42, "f000042.exr"},
      {"f####.exr", 123456, "f123456.exr"},  // wider numbers are not truncated
      {"f@.exr", 5, "f5.exr"},               // '@': one digit each
      {"f@@@.exr", 5, "f005.exr"},
      {"f%04d.exr", 12, "f0012.exr"},
      {"f%d.exr", 12, "f12.exr"},
      {"f%d.exr", 0, "f0.exr"},
      {"f%%_%03d.exr", 9, "f%_009.exr"},  // "%%" is a literal percent
      {"a#b##c", 3, "a0003b03c"},         // every placeholder is expanded
      {"f####.exr", -7, "f-007.exr"},     // sign inside the width, like printf
      {"f%04d.exr", -7, "f-007.exr"},
      {"still.exr", 3, "still.exr"},  // no placeholder: unchanged
  };
  for (const Row& row : table) {
    INFO(row.pattern << " at frame " << row.frame);
    CHECK(expand_frame_pattern(row.pattern, row.frame) == row.expected);
  }
}

TEST_CASE("has_frame_placeholder tells patterns from plain names", "[frame_pattern]") {
  CHECK(has_frame_placeholder("f.####.exr"));
  CHECK(has_frame_placeholder("f.#.exr"));
  CHECK(has_frame_placeholder("f.@@.exr"));
  CHECK(has_frame_placeholder("f.%04d.exr"));
  CHECK(has_frame_placeholder("f.%d.exr"));
  CHECK_FALSE(has_frame_placeholder("f.exr"));
  CHECK_FALSE(has_frame_placeholder("100%%.exr"));
  CHECK_FALSE(has_frame_placeholder(""));
}

TEST_CASE("unsupported printf sequences are rejected with their position", "[frame_pattern]") {
  for (const char* pattern : {"f%s.exr", "f%5d.exr", "f%.exr", "f%", "f%04x.exr", "f%00d.exr"}) {
    INFO(pattern);
    CHECK_THROWS_AS(expand_frame_pattern(pattern, 1), std::invalid_argument);
    CHECK_THROWS_AS(has_frame_placeholder(pattern), std::invalid_argument);
  }
  CHECK_THROWS_WITH(expand_frame_pattern("ab%s", 1), Catch::Contains("position 2") && Catch::Contains("%s"));
}
