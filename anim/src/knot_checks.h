#pragma once
// Checks of knot data shared by Curve's construction and editing (internal to pace_anim). Each
// throws std::invalid_argument naming the knot.
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "number_text.h"
#include "pace/anim/knot.h"

namespace pace::anim::detail {

inline std::string knot_label(std::size_t i) { return "knot " + std::to_string(i); }

// Within ±max_magnitude (pace/anim/knot.h): "<label>: <what> <x> is beyond ±1e+100".
inline void require_magnitude(const std::string& label, const std::string& what, double x) {
  if (!std::isfinite(x)) throw std::invalid_argument(label + ": " + what + " " + number_text(x) + " is not finite");
  if (std::abs(x) > max_magnitude)
    throw std::invalid_argument(label + ": " + what + " " + number_text(x) + " is beyond ±" +
                                number_text(max_magnitude));
}

inline void require_representable(std::size_t knot, const char* what, double x) {
  require_magnitude(knot_label(knot), what, x);
}

// `later` (the time of knot `knot`) must be at least min_knot_spacing (pace/anim/knot.h) after `earlier`.
inline void require_spacing(std::size_t knot, double earlier, double later) {
  if (later - earlier < min_knot_spacing)
    throw std::invalid_argument(knot_label(knot) + ": time " + number_text(later) + " is less than " +
                                number_text(min_knot_spacing) + " after the time " + number_text(earlier) +
                                " before it");
}

inline void require_known(std::size_t knot, SlopeRule rule) {
  if (static_cast<unsigned>(rule) > static_cast<unsigned>(SlopeRule::user))
    throw std::invalid_argument(knot_label(knot) + ": unknown slope rule " + std::to_string(static_cast<int>(rule)));
}

inline void require_known(std::size_t knot, Interpolation interpolation) {
  if (static_cast<unsigned>(interpolation) > static_cast<unsigned>(Interpolation::step))
    throw std::invalid_argument(knot_label(knot) + ": unknown interpolation " +
                                std::to_string(static_cast<int>(interpolation)));
}

inline void require_known(const char* side, Extrapolation extrapolation) {
  if (static_cast<unsigned>(extrapolation) > static_cast<unsigned>(Extrapolation::linear))
    throw std::invalid_argument(std::string("unknown extrapolation ") +
                                std::to_string(static_cast<int>(extrapolation)) + " " + side);
}

}  // namespace pace::anim::detail
