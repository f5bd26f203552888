#include "pace/sequence/shading_mode.h"

#include "pace/base/closest_match.h"
#include "pace/base/input_error.h"

namespace pace::sequence {

bool speed_shading_requested(const std::string& word) {
  if (word == shading_speed) return true;
  if (word == shading_lit) return false;
  throw base::InputError(base::unknown_value_message("--shading", word, {shading_lit, shading_speed}));
}

}  // namespace pace::sequence
