#pragma once
// The one look-at basis: the camera (its rays and projection), the exporter (a camera node's
// rotation), the asset key light and the benchmarks' bare-Embree camera all orient a view with it.

#include <glm/glm.hpp>

namespace pace::world {

// Below this |sin(angle between up and the view)| the image orientation is numerically meaningless.
inline constexpr double min_up_sine = 1e-9;

// A right-handed orthonormal frame looking from a position towards a point: forward towards it,
// right = forward × up normalised (image x), up = right × forward (image −y). `up` need not be
// orthogonal to the view, nor unit.
struct LookAtBasis {
  enum class Failure { none, look_at_is_position, up_is_zero, up_along_view };
  glm::dvec3 forward{0, 0, -1};
  glm::dvec3 right{1, 0, 0};
  glm::dvec3 up{0, 1, 0};
  // Not none: the vectors above are not a frame (a view of no direction, or no way to tell up).
  Failure failure = Failure::none;
};

[[nodiscard]] LookAtBasis look_at_basis(glm::dvec3 position, glm::dvec3 look_at, glm::dvec3 up) noexcept;

// The basis as a rotation: columns right, up and −forward (glTF's and OpenGL's camera, looking
// down its local −Z with +Y up).
[[nodiscard]] glm::dmat3 look_at_rotation(const LookAtBasis& basis) noexcept;

}  // namespace pace::world
