// "Did you mean": a few letters off is a typo, a third of the word off is another word.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "pace/base/closest_match.h"

using pace::base::closest_match;

TEST_CASE("closest_match: the nearest candidate by edit distance, when it is a likely typo") {
  const std::vector<std::string> shapes = {"sphere", "box", "plane", "cylinder"};
  CHECK(closest_match("sphre", shapes) == std::optional<std::string>("sphere"));       // one deletion
  CHECK(closest_match("cylindre", shapes) == std::optional<std::string>("cylinder"));  // two substitutions
  CHECK(closest_match("bx", shapes) == std::optional<std::string>("box"));
  CHECK(closest_match("torus", shapes) == std::nullopt);  // 4 edits from "box", more than 2
  CHECK(closest_match("sphere", {}) == std::nullopt);
}
