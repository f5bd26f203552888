#pragma once
// "Did you mean": the likely intended word among the known ones, for messages about names.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pace::base {

// The candidate closest to `word` by edit distance, when it is close enough to be a likely typo.
std::optional<std::string> closest_match(std::string_view word, const std::vector<std::string>& candidates);

// The one wording of a word that is not among the choices, for the command line and the Python
// module alike: '--ease: unknown value "sin" (did you mean "sine"?); expected one of sine, ...'.
// `argument` names where the word was given (an option, a keyword).
std::string unknown_value_message(std::string_view argument, std::string_view word,
                                  const std::vector<std::string>& choices);

}  // namespace pace::base
