// Frame patterns: the renderer's names, and the frames found on disk.
#include <catch2/catch.hpp>

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "pace/image/sequence_pattern.h"
#include "scratch_directory.h"

using pace::image::SequencePattern;
using pace::test::ScratchDirectory;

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
      {"a.##.b.@@.png", 3, "a.03.b.03.png"},  // every placeholder gets the frame
      {"100%%.%d.png", 2, "100%.2.png"},
  };
  for (const Row& row : table) {
    INFO(row.pattern << " frame " << row.frame);
    CHECK(SequencePattern(row.pattern).path_for(row.frame) == row.expected);
  }
}

TEST_CASE("text without a frame token is a single file", "[compare][pattern]") {
  CHECK_FALSE(SequencePattern::has_frame_token("out/ball.0001.png"));
  CHECK_FALSE(SequencePattern::has_frame_token("100%%.png"));
  CHECK(SequencePattern::has_frame_token("ball.#.png"));
  CHECK(SequencePattern::has_frame_token("ball.@.png"));
  CHECK(SequencePattern::has_frame_token("ball.%d.png"));
  CHECK_THROWS_AS(SequencePattern("ball.png"), std::invalid_argument);
}

TEST_CASE("malformed frame patterns are rejected with the reason", "[compare][pattern]") {
  CHECK_THROWS_WITH(SequencePattern("shot_####/beauty.png"), Catch::Contains("file name"));
  CHECK_THROWS_WITH(SequencePattern::has_frame_token("ball.%5d.png"), Catch::Contains("%5d"));
  CHECK_THROWS_AS(SequencePattern("100%.png"), std::invalid_argument);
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
  CHECK(SequencePattern(scratch.file("ball.####.png")).frames_on_disk() == expected);
  CHECK(SequencePattern(scratch.file("ball.%04d.png")).frames_on_disk() == expected);
  CHECK(SequencePattern(scratch.file("ball.@@.png")).frames_on_disk() == std::vector<int>{1, 12345});
  CHECK(SequencePattern(scratch.file("nowhere/ball.####.png")).frames_on_disk().empty());
}

TEST_CASE("frames on disk are found for negative frames and several placeholders", "[compare][pattern]") {
  ScratchDirectory scratch;
  for (const char* name : {"v2_shot-0005.png", "v2_shot--003.png", "v2_shot-0005_0005.exr",
                           "v2_shot-0005_0006.exr"})  // placeholders disagree: no frame
    std::ofstream(scratch.file(name)) << "x";
  CHECK(SequencePattern(scratch.file("v2_shot-####.png")).frames_on_disk() == std::vector<int>{-3, 5});
  CHECK(SequencePattern(scratch.file("v2_shot-####_####.exr")).frames_on_disk() == std::vector<int>{5});
}
