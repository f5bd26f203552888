#include "pace/world/look_at.h"

namespace pace::world {

LookAtBasis look_at_basis(glm::dvec3 position, glm::dvec3 look_at, glm::dvec3 up) noexcept {
  LookAtBasis basis;
  const glm::dvec3 view = look_at - position;
  if (glm::length(view) == 0.0) {
    basis.failure = LookAtBasis::Failure::look_at_is_position;
    return basis;
  }
  if (glm::length(up) == 0.0) {
    basis.failure = LookAtBasis::Failure::up_is_zero;
    return basis;
  }
  basis.forward = glm::normalize(view);
  const glm::dvec3 side = glm::cross(basis.forward, glm::normalize(up));
  if (!(glm::length(side) >= min_up_sine)) {
    basis.failure = LookAtBasis::Failure::up_along_view;
    return basis;
  }
  basis.right = glm::normalize(side);
  basis.up = glm::cross(basis.right, basis.forward);
  return basis;
}

glm::dmat3 look_at_rotation(const LookAtBasis& basis) noexcept {
  return glm::dmat3(basis.right, basis.up, -basis.forward);
}

}  // namespace pace::world
