#include "pace/world/frame_description.h"

#include <cmath>

namespace pace::world {

bool is_renderable_transform(const glm::dmat4& m) noexcept {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r]) || std::abs(m[c][r]) > max_transform_entry) return false;
    }
  }
  const double determinant = glm::determinant(glm::dmat3(m));
  return std::isfinite(determinant) && std::abs(determinant) > min_transform_determinant;
}

}  // namespace pace::world
