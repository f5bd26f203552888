#include <climits>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "pace/image/frame_list.h"

using pace::image::format_frame_list;
using pace::image::parse_frame_list;

TEST_CASE("frame lists expand single frames, ranges and stepped ranges", "[frame_list]") {
  struct Row {
    const char* spec;
    std::vector<int> expected;
  };
  const Row table[] = {
      {"5", {5}},
      {"1-4", {1, 2, 3, 4}},
      {"1-10x3", {1, 4, 7, 10}},
      {"1-9x3", {1, 4, 7}},  // the step never passes the end
      {"3-3", {3}},
      {"1-48x2,60", {}},                   // filled below
      {"10,1-3", {1, 2, 3, 10}},           // sorted
      {"1-5,3-7", {1, 2, 3, 4, 5, 6, 7}},  // duplicates removed
      {" 2 , 4 ", {2, 4}},                 // spaces around items
      {"-3--1", {-3, -2, -1}},             // negative frames
      {"-2-1", {-2, -1, 0, 1}},
      {"0", {0}},
      {"1-5X2", {1, 3, 5}},
  };
  for (const Row& row : table) {
    INFO(row.spec);
    std::vector<int> expected = row.expected;
    if (std::string(row.spec) == "1-48x2,60") {
      for (int frame = 1; frame <= 47; frame += 2) expected.push_back(frame);
      expected.push_back(60);
    }
    CHECK(parse_frame_list(row.spec) == expected);
  }
}

TEST_CASE("malformed frame lists are rejected naming the bad item", "[frame_list]") {
  struct Row {
    const char* spec;
    const char* named;  // text the message must contain
  };
  const Row table[] = {
      {"", "empty"},
      {"  ", "empty"},
      {"1,,2", "empty item"},
      {"1,", "empty item"},
      {"10-1", "\"10-1\": reversed"},
      {"1-10x0", "\"1-10x0\": step"},
      {"1-10x-2", "\"1-10x-2\": step"},
      {"a", "\"a\""},
      {"1-", "\"1-\""},
      {"1-5x", "\"1-5x\""},
      {"1-5y2", "\"1-5y2\": unexpected"},
      {"1.5", "\"1.5\": unexpected"},
      {"3,99999999999", "\"99999999999\""},
      {"1 - 5", "\"1 - 5\""},
  };
  for (const Row& row : table) {
    INFO(row.spec);
    CHECK_THROWS_AS(parse_frame_list(row.spec), std::invalid_argument);
    CHECK_THROWS_WITH(parse_frame_list(row.spec), Catch::Contains(row.named));
  }
}

TEST_CASE("frame lists are written back in their shortest form", "[frame_list]") {
  struct Row {
    std::vector<int> frames;
    const char* expected;
  };
  const Row table[] = {
      {{}, ""},
      {{7}, "7"},
      {{1, 2}, "1-2"},
      {{1, 2, 3}, "1-3"},
      {{1, 3}, "1,3"},  // two frames a step apart are no shorter as a stepped range
      {{1, 3, 5}, "1-5x2"},
      {{1, 4, 7, 10, 11, 12}, "1-10x3,11-12"},  // the first run takes 10; 11-12 follow
      {{1, 3, 4, 5}, "1,3-5"},
      {{1, 2, 3, 10, 20, 30, 31}, "1-3,10-30x10,31"},
      {{-3, -2, -1, 0}, "-3-0"},
      {{-5, -3}, "-5,-3"},
      {{19, 20}, "19-20"},
      {{INT_MIN, 0, INT_MAX}, "-2147483648,0,2147483647"},  // steps differ by one: no run
      {{-2000000000, 0, 2000000000}, "-2000000000-2000000000x2000000000"},
  };
  for (const Row& row : table) {
    INFO(row.expected);
    CHECK(format_frame_list(row.frames) == row.expected);
    if (!row.frames.empty()) CHECK(parse_frame_list(row.expected) == row.frames);
  }
}
