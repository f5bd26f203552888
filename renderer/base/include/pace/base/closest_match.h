#pragma once
// "Did you mean": the likely intended word among the known ones, for messages about names.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pace::base {

// The candidate closest to `word` by edit distance, when it is close enough to be a likely typo.
std::optional<std::string> closest_match(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace pace::base
