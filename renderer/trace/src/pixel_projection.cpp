#include "pixel_projection.h"

namespace pace::trace {

PixelProjection PixelProjection::of(const world::Camera& camera) noexcept {
  const world::RayBasis basis = camera.ray_basis();
  PixelProjection projection;
  projection.perspective = basis.origin_dx == glm::dvec3(0.0) && basis.origin_dy == glm::dvec3(0.0);
  // Columns: what one pixel right, one pixel down and one unit of depth add to the point.
  const glm::dmat3 columns = projection.perspective
                                 ? glm::dmat3(basis.direction_dx, basis.direction_dy, basis.direction)
                                 : glm::dmat3(basis.origin_dx, basis.origin_dy, basis.direction);
  const glm::dmat3 inverse = glm::inverse(columns);
  const glm::dvec3 shift = -(inverse * basis.origin);  // the rows act on p - origin
  // glm is column-major: inverse[c][r] is row r, column c.
  projection.a = glm::dvec4(inverse[0][0], inverse[1][0], inverse[2][0], shift.x);
  projection.b = glm::dvec4(inverse[0][1], inverse[1][1], inverse[2][1], shift.y);
  projection.depth = glm::dvec4(inverse[0][2], inverse[1][2], inverse[2][2], shift.z);
  return projection;
}

PixelProjection PixelProjection::after(const glm::dmat4& transform) const noexcept {
  // Each row as a row vector times the matrix.
  PixelProjection composed = *this;
  composed.a = a * transform;
  composed.b = b * transform;
  composed.depth = depth * transform;
  return composed;
}

}  // namespace pace::trace
