#pragma once
// Whether every component of a vector is finite: what the renderer requires of every position,
// direction and colour it is given (internal to pace_trace).

#include <cmath>

#include <glm/glm.hpp>

namespace pace::world {

inline bool is_finite(glm::dvec3 v) noexcept { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
inline bool is_finite(glm::vec4 v) noexcept {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

}  // namespace pace::world
