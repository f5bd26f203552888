#pragma once
// The one colour map of speed, slow to fast, that the strobe image's ticks (pace speed --strobe) and
// `pace render --shading speed` share (docs/images.md): display-referred sRGB in [0, 1].

#include <glm/glm.hpp>

namespace pace::image {

// A ramp for x in [0, 1] (clamped; NaN reads as 0) through five evenly spaced stops, linear between
// them in sRGB: blue (0.20, 0.30, 1.00), cyan (0.10, 0.85, 1.00), green (0.15, 0.90, 0.25), yellow
// (1.00, 0.90, 0.10), red (1.00, 0.15, 0.10).
[[nodiscard]] glm::vec3 speed_ramp(double x) noexcept;

// The colour of `speed` against `mean`: speed_ramp(0.5 + (speed / mean − 1)), the middle when they
// are equal, its blue end at half the mean or less, its red end at one and a half times or more;
// the middle when the mean is 0.
[[nodiscard]] glm::vec3 relative_speed_color(double speed, double mean) noexcept;

}  // namespace pace::image
