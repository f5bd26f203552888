// Chunk arithmetic of `pace farm`: tables of hand-counted chunks over contiguous, stepped and
// scattered frame lists, the last chunk clamped.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <vector>

#include "pace/farm/farm_chunks.h"

using pace::cli::chunks_holding;
using pace::cli::FarmChunk;
using pace::cli::split_into_chunks;

namespace {

std::vector<int> range(int first, int last, int step = 1) {
  std::vector<int> frames;
  for (int f = first; f <= last; f += step) frames.push_back(f);
  return frames;
}

}  // namespace

TEST_CASE("a frame list splits into chunks of N, the last one clamped", "[farm]") {
  struct Row {
    const char* what;
    std::vector<int> frames;
    int size;
    std::vector<std::vector<int>> expected;
  };
  const Row table[] = {
      {"20 frames in 3s",
       range(1, 20),
       3,
       {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}, {13, 14, 15}, {16, 17, 18}, {19, 20}}},
      {"an even split", range(1, 6), 3, {{1, 2, 3}, {4, 5, 6}}},
      {"one frame", {7}, 5, {{7}}},
      {"chunk larger than the list", range(1, 4), 10, {{1, 2, 3, 4}}},
      {"chunks of one", range(3, 5), 1, {{3}, {4}, {5}}},
      {"a stepped list 1-48x2,60", {1, 3, 5, 7, 9, 60}, 4, {{1, 3, 5, 7}, {9, 60}}},
      {"negative frames", range(-3, 2), 4, {{-3, -2, -1, 0}, {1, 2}}},
      {"a lone last frame", range(1, 7), 3, {{1, 2, 3}, {4, 5, 6}, {7}}},
      {"no frames", {}, 3, {}},
  };
  for (const Row& row : table) {
    INFO(row.what);
    const std::vector<FarmChunk> chunks = split_into_chunks(row.frames, row.size);
    REQUIRE(chunks.size() == row.expected.size());
    for (std::size_t i = 0; i < chunks.size(); ++i) {
      CHECK(chunks[i].index == static_cast<int>(i));
      CHECK(chunks[i].frames == row.expected[i]);
    }
  }
}

TEST_CASE("a chunk size below one is rejected", "[farm]") {
  CHECK_THROWS_AS(split_into_chunks(range(1, 5), 0), std::invalid_argument);
  CHECK_THROWS_AS(split_into_chunks(range(1, 5), -3), std::invalid_argument);
}

TEST_CASE("the chunks holding missing frames are found", "[farm]") {
  const std::vector<FarmChunk> chunks = split_into_chunks(range(1, 20), 3);  // 1-3, 4-6, …, 19-20
  struct Row {
    std::vector<int> missing;
    std::vector<int> expected;
  };
  const Row table[] = {
      {{}, {}},          {{5, 17}, {1, 5}}, {{4, 5, 6}, {1}},
      {{1, 20}, {0, 6}}, {{3, 4}, {0, 1}},  {{21, 99}, {}},  // frames of no chunk
  };
  for (const Row& row : table) CHECK(chunks_holding(chunks, row.missing) == row.expected);
}
