#include "pace/world/camera.h"

#include <cmath>
#include <stdexcept>

#include <fmt/core.h>
#include <glm/gtc/constants.hpp>

#include "pace/world/finite.h"
#include "pace/world/look_at.h"

namespace pace::world {

Camera::Camera(const CameraPose& pose, int width, int height)
    : projection_(pose.projection), width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument(fmt::format("camera: image size {}x{} must be positive", width, height));
  }
  if (!is_finite(pose.position) || !is_finite(pose.look_at) || !is_finite(pose.up)) {
    throw std::invalid_argument("camera: position, look_at and up must be finite");
  }
  const LookAtBasis basis = look_at_basis(pose.position, pose.look_at, pose.up);
  switch (basis.failure) {
    case LookAtBasis::Failure::none: break;
    case LookAtBasis::Failure::look_at_is_position: throw std::invalid_argument("camera: look_at equals position");
    case LookAtBasis::Failure::up_is_zero: throw std::invalid_argument("camera: up is the zero vector");
    case LookAtBasis::Failure::up_along_view:
      throw std::invalid_argument("camera: up is parallel to the view direction");
  }
  forward_ = basis.forward;
  right_ = basis.right;
  up_ = basis.up;
  position_ = pose.position;

  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  if (pose.projection == CameraPose::Projection::perspective) {
    if (!(pose.fov_y_degrees > 0.0 && pose.fov_y_degrees < 180.0)) {
      throw std::invalid_argument(fmt::format("camera: fov_y_degrees {} must be in (0, 180)", pose.fov_y_degrees));
    }
    half_height_ = std::tan(0.5 * glm::radians(pose.fov_y_degrees));
  } else {
    if (!(pose.view_height > 0.0 && std::isfinite(pose.view_height))) {
      throw std::invalid_argument(fmt::format("camera: view_height {} must be positive", pose.view_height));
    }
    half_height_ = 0.5 * pose.view_height;
  }
  half_width_ = half_height_ * aspect;
  if (!(pose.near_clip >= 0.0 && std::isfinite(pose.near_clip))) {
    throw std::invalid_argument(fmt::format("camera: near_clip {} must be finite and >= 0", pose.near_clip));
  }
  near_clip_ = pose.near_clip;
}

Ray Camera::ray(double px, double py) const noexcept {
  // Image plane coordinates in [-1, 1], y up.
  const double sx = 2.0 * px / width_ - 1.0;
  const double sy = 1.0 - 2.0 * py / height_;
  const glm::dvec3 offset = (sx * half_width_) * right_ + (sy * half_height_) * up_;
  if (projection_ == CameraPose::Projection::perspective) {
    const glm::dvec3 direction = glm::normalize(forward_ + offset);
    // The ray starts on the near plane: near_clip along the view axis, further along an oblique ray.
    return {position_ + direction * (near_clip_ / glm::dot(direction, forward_)), direction};
  }
  return {position_ + offset + forward_ * near_clip_, forward_};
}

RayBasis Camera::ray_basis() const noexcept {
  // ray(px, py) with sx = 2 px / width - 1 and sy = 1 - 2 py / height, written as linear functions.
  const glm::dvec3 corner = -half_width_ * right_ + half_height_ * up_;  // offset at (px, py) = (0, 0)
  const glm::dvec3 per_px = (2.0 * half_width_ / width_) * right_;
  const glm::dvec3 per_py = (-2.0 * half_height_ / height_) * up_;
  if (projection_ == CameraPose::Projection::perspective) {
    return {position_, glm::dvec3(0.0), glm::dvec3(0.0), forward_ + corner, per_px, per_py, near_clip_};
  }
  return {position_ + corner, per_px, per_py, forward_, glm::dvec3(0.0), glm::dvec3(0.0), near_clip_};
}

std::optional<glm::dvec2> Camera::project(glm::dvec3 world) const noexcept {
  const glm::dvec3 d = world - position_;
  const double depth = glm::dot(d, forward_);
  double x = glm::dot(d, right_);
  double y = glm::dot(d, up_);
  if (projection_ == CameraPose::Projection::perspective) {
    if (!(depth > 0.0)) return std::nullopt;
    x /= depth;
    y /= depth;
  } else if (!(depth >= 0.0)) {
    return std::nullopt;
  }
  const double sx = x / half_width_;
  const double sy = y / half_height_;
  return glm::dvec2{0.5 * (sx + 1.0) * width_, 0.5 * (1.0 - sy) * height_};
}

}  // namespace pace::world
