#include "pace/image/speed_color_map.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace pace::image {

glm::vec3 speed_ramp(double x) noexcept {
  static constexpr std::array<glm::vec3, 5> stops = {glm::vec3{0.20f, 0.30f, 1.00f}, glm::vec3{0.10f, 0.85f, 1.00f},
                                                     glm::vec3{0.15f, 0.90f, 0.25f}, glm::vec3{1.00f, 0.90f, 0.10f},
                                                     glm::vec3{1.00f, 0.15f, 0.10f}};
  const double clamped = std::clamp(std::isnan(x) ? 0.0 : x, 0.0, 1.0) * (stops.size() - 1);
  const auto low = std::min(static_cast<std::size_t>(clamped), stops.size() - 2);
  const auto f = static_cast<float>(clamped - static_cast<double>(low));
  return stops[low] * (1.0f - f) + stops[low + 1] * f;
}

glm::vec3 relative_speed_color(double speed, double mean) noexcept {
  if (!(std::abs(mean) > 0)) return speed_ramp(0.5);
  return speed_ramp(0.5 + (speed / mean - 1.0));
}

}  // namespace pace::image
