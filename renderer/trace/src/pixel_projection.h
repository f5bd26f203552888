#pragma once
// A camera's world point -> pixel map (world::Camera::project) as one affine map to homogeneous
// pixel coordinates, (a, b, depth) = rows · (p, 1), pixel (a, b) / depth for a perspective camera
// and (a, b) for an orthographic one, so that it composes with an instance's object -> world
// transforms once per frame (the motion pass: instance_motion.h) instead of once per sample.

#include <glm/glm.hpp>

#include "pace/world/camera.h"

namespace pace::trace {

struct PixelProjection {
  glm::dvec4 a{0.0}, b{0.0}, depth{0.0};  // rows over (x, y, z, 1); depth along the view axis, world units
  bool perspective = true;

  // The camera's map, from its ray basis: a perspective ray through pixel (px, py) reaches
  // origin + depth · (direction + px · direction_dx + py · direction_dy), so the inverse of the
  // 3x3 of those columns gives (depth · px, depth · py, depth); an orthographic one
  // origin + px · origin_dx + py · origin_dy + depth · direction, giving (px, py, depth).
  static PixelProjection of(const world::Camera& camera) noexcept;

  // The map of `transform · p`: this projection after `transform` (object -> world, say).
  [[nodiscard]] PixelProjection after(const glm::dmat4& transform) const noexcept;

  // Where `p` lands, in continuous pixel coordinates (x right, y down); false where
  // world::Camera::project gives nothing (not in front of the camera), `pixel` then unset.
  [[nodiscard]] bool project(const glm::dvec4& p, glm::dvec2& pixel) const noexcept {
    const double d = glm::dot(depth, p);
    if (perspective) {
      if (!(d > 0.0)) return false;
      pixel = glm::dvec2(glm::dot(a, p), glm::dot(b, p)) / d;
      return true;
    }
    if (!(d >= 0.0)) return false;
    pixel = glm::dvec2(glm::dot(a, p), glm::dot(b, p));
    return true;
  }

  bool operator==(const PixelProjection&) const = default;
};

}  // namespace pace::trace
