// Frame patterns and frame lists: tables of expected expansions, and the frames found on disk.
#include <catch2/catch.hpp>

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "compare_frame_list.h"
#include "compare_frame_pattern.h"
#include "compare_test_support.h"

using pace::cli::FramePattern;
using pace::cli::parse_frame_list;
using pace::cli::test::ScratchDirectory;

TEST_CASE("frame patterns expand as the renderer names its frames", "[compare][pattern]") {
  struct Row {
    const char* pattern;
    int frame;
    const char* expected;
  };
  const Row table[] = {
      {"out/ball.####.png", 1, "out/ball.0001.png"},
      {"out/ball.####.png", 12345, "out/ball.12345.png"},  // wider than the run: all digits kept
      {"out/ball.#.png", 7, "out/ball.0007.png"},          // a lone '#' means 4 digits
      {"ball.##.exr", 3, "ball.03.exr"},
      {"ball.######.exr", 42, "ball.000042.exr"},
      {"ball.@.png", 7, "ball.7.png"},  // '@' pads one digit each
      {"ball.@@@.png", 7, "ball.007.png"},
      {"ball.%04d.png", 48, "ball.0048.png"},
      {"ball.%d.png", 48, "ball.48.png"},
      {"ball.%d.png", 0, "ball.0.png"},
      {"ball_%03d", 5, "ball_005"},
      {"ball.####.png", -3, "ball.-003.png"},  // printf's sign rule
      {"/abs/dir/f.####.tif", 10, "/abs/dir/f.0010.tif"},
  };
  for (const Row& row : table) {
    INFO(row.pattern << " frame " << row.frame);
    CHECK(FramePattern(row.pattern).path_for(row.frame) == row.expected);
  }
}

TEST_CASE("text without a frame token is a single file", "[compare][pattern]") {
  CHECK_FALSE(FramePattern::has_frame_token("out/ball.0001.png"));
  CHECK_FALSE(FramePattern::has_frame_token("100%.png"));
  CHECK_FALSE(FramePattern::has_frame_token("ball.%5d.png"));  // space padding is not a frame token
  CHECK(FramePattern::has_frame_token("ball.#.png"));
  CHECK(FramePattern::has_frame_token("ball.@.png"));
  CHECK(FramePattern::has_frame_token("ball.%d.png"));
  CHECK_THROWS_AS(FramePattern("ball.png"), std::invalid_argument);
}

TEST_CASE("malformed frame patterns are rejected with the reason", "[compare][pattern]") {
  CHECK_THROWS_WITH(FramePattern("a.##.b.@@.png"), Catch::Contains("2 frame tokens"));
  CHECK_THROWS_WITH(FramePattern("shot_####/beauty.png"), Catch::Contains("file name"));
}

TEST_CASE("frames on disk are those whose names the pattern writes", "[compare][pattern]") {
  ScratchDirectory scratch;
  for (const char* name : {"ball.0001.png", "ball.0002.png", "ball.0010.png", "ball.12345.png",
                           "ball.01.png",     // wrong padding: not frame 1
                           "ball.0003.exr",   // other suffix
                           "ball.00x4.png",   // not digits
                           "bowl.0005.png"})  // other prefix
    std::ofstream(scratch.file(name)) << "x";
  const std::vector<int> expected{1, 2, 10, 12345};
  CHECK(FramePattern(scratch.file("ball.####.png")).frames_on_disk() == expected);
  CHECK(FramePattern(scratch.file("ball.%04d.png")).frames_on_disk() == expected);
  CHECK(FramePattern(scratch.file("ball.@@.png")).frames_on_disk() == std::vector<int>{1, 12345});
  CHECK(FramePattern(scratch.file("nowhere/ball.####.png")).frames_on_disk().empty());
}

TEST_CASE("frame lists expand to ascending unique frames", "[compare][frames]") {
  struct Row {
    const char* list;
    std::vector<int> expected;
  };
  const Row table[] = {
      {"60", {60}},
      {"1-5", {1, 2, 3, 4, 5}},
      {"1-9x2", {1, 3, 5, 7, 9}},
      {"1-10x4", {1, 5, 9}},
      {"1-48x2,60", {1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 25, 27, 29, 31, 33, 35, 37, 39, 41, 43,
                     45, 47, 60}},
      {"5,1,3,1", {1, 3, 5}},
      {"3-3", {3}},
      {"-2-1", {-2, -1, 0, 1}},
      {"-5--3", {-5, -4, -3}},
      {" 1 , 2 ", {1, 2}},
  };
  for (const Row& row : table) {
    INFO(row.list);
    CHECK(parse_frame_list(row.list) == row.expected);
  }
}

TEST_CASE("malformed frame lists name the bad item", "[compare][frames]") {
  CHECK_THROWS_WITH(parse_frame_list("1-5,x"), Catch::Contains("\"x\""));
  CHECK_THROWS_WITH(parse_frame_list("9-1"), Catch::Contains("\"9-1\"") && Catch::Contains("before it starts"));
  CHECK_THROWS_WITH(parse_frame_list("1-9x0"), Catch::Contains("step must be positive"));
  CHECK_THROWS_WITH(parse_frame_list("1-9y2"), Catch::Contains("'x'"));
  CHECK_THROWS_WITH(parse_frame_list("1,,2"), Catch::Contains("empty item"));
  CHECK_THROWS_WITH(parse_frame_list(""), Catch::Contains("empty item"));
  CHECK_THROWS_WITH(parse_frame_list("1-99999999999"), Catch::Contains("out of range"));
  CHECK_THROWS_WITH(parse_frame_list("0-2000000000"), Catch::Contains("too many frames"));
}
