#pragma once
// Rays for pixels and the inverse, world point to pixel, for a pinhole or orthographic camera.
// Pixel coordinates are continuous: x right, y down, origin at the top-left image corner,
// pixel (i, j) spans [i, i+1) x [j, j+1), so its centre is (i + 0.5, j + 0.5).

#include <optional>

#include <glm/glm.hpp>

#include "pace/world/frame_description.h"

namespace pace::world {

struct Ray {
  glm::dvec3 origin;
  glm::dvec3 direction;  // unit length
};

// The camera's rays as linear functions of the continuous pixel position (px, py), for generating
// many rays at once: origin + px * origin_dx + py * origin_dy and, not normalised,
// direction + px * direction_dx + py * direction_dy. Perspective rays share the origin;
// orthographic rays share the direction. Every direction has unit length along the view axis, so
// the near plane is at the same ray parameter near_t (= near_clip) for every ray.
struct RayBasis {
  glm::dvec3 origin;
  glm::dvec3 origin_dx;
  glm::dvec3 origin_dy;
  glm::dvec3 direction;
  glm::dvec3 direction_dx;
  glm::dvec3 direction_dy;
  double near_t = 0;  // rays start at origin + near_t * direction: on the near plane
};

class Camera {
 public:
  // Throws std::invalid_argument for a non-positive image size, a camera looking at its own
  // position, an `up` parallel to the view, a field of view outside (0, 180) degrees or a
  // non-positive orthographic view height, or a negative or non-finite near_clip.
  Camera(const CameraPose& pose, int width, int height);

  // The ray through continuous pixel position (px, py). Rays start on the near plane (the plane
  // through the camera position, perpendicular to the view, when near_clip is 0).
  [[nodiscard]] Ray ray(double px, double py) const noexcept;

  // The same rays as ray(), as linear functions of the pixel position (directions not normalised),
  // starting at the camera position (perspective) or on the image plane (orthographic), with the
  // near plane at near_t.
  [[nodiscard]] RayBasis ray_basis() const noexcept;

  // Where `world` lands in continuous pixel coordinates, or nothing if it is not in front of
  // the camera (behind the pinhole, or behind the orthographic image plane). Points outside
  // the frame still project, to coordinates outside [0, width) x [0, height).
  [[nodiscard]] std::optional<glm::dvec2> project(glm::dvec3 world) const noexcept;

  [[nodiscard]] int width() const noexcept { return width_; }
  [[nodiscard]] int height() const noexcept { return height_; }

 private:
  CameraPose::Projection projection_;
  glm::dvec3 position_;
  glm::dvec3 forward_;  // unit, towards look_at
  glm::dvec3 right_;    // unit, image x
  glm::dvec3 up_;       // unit, image -y
  // Half extents of the image plane: at unit distance for perspective, in world units for
  // orthographic.
  double half_width_;
  double half_height_;
  double near_clip_ = 0;  // world units along the view axis
  int width_;
  int height_;
};

}  // namespace pace::world
