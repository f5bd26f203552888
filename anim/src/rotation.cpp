#include "pace/anim/rotation.h"

#include <cctype>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace pace::anim {

glm::dvec3 euler_axis(char letter) noexcept {
  switch (letter) {
    case 'X': return {1.0, 0.0, 0.0};
    case 'Y': return {0.0, 1.0, 0.0};
    default: return {0.0, 0.0, 1.0};
  }
}

glm::dmat3 axis_angle_matrix(glm::dvec3 a, double angle_degrees) noexcept {
  const double radians = glm::radians(angle_degrees);
  const double c = std::cos(radians);
  const double s = std::sin(radians);
  const double k = 1.0 - c;
  // Rodrigues' formula R = c I + s [a]x + (1 - c) a a^T; glm matrices are indexed [column][row].
  glm::dmat3 r;
  r[0] = {c + k * a.x * a.x, k * a.x * a.y + s * a.z, k * a.x * a.z - s * a.y};
  r[1] = {k * a.y * a.x - s * a.z, c + k * a.y * a.y, k * a.y * a.z + s * a.x};
  r[2] = {k * a.z * a.x + s * a.y, k * a.z * a.y - s * a.x, c + k * a.z * a.z};
  return r;
}

HingeRotation::HingeRotation(glm::dvec3 axis, ScalarChannel angle_degrees, std::string timing_name)
    : timing(std::move(timing_name)), angle_(std::move(angle_degrees)) {
  const double length = glm::length(axis);
  if (!std::isfinite(length) || !(length > 0.0)) throw std::invalid_argument("hinge axis must be finite and non-zero");
  axis_ = axis / length;
}

glm::dmat3 HingeRotation::evaluate(double u) const noexcept { return axis_angle_matrix(axis_, angle_.evaluate(u)); }

EulerRotation::EulerRotation(std::string order, std::vector<ScalarChannel> angles_degrees, std::string timing_name)
    : timing(std::move(timing_name)), order_(std::move(order)), angles_(std::move(angles_degrees)) {
  if (order_.size() < 2 || order_.size() > 3)
    throw std::invalid_argument("Euler order \"" + order_ + "\" must have 2 or 3 axes");
  for (std::size_t i = 0; i < order_.size(); ++i) {
    const char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(order_[i])));
    if (letter != 'X' && letter != 'Y' && letter != 'Z')
      throw std::invalid_argument("Euler order \"" + order_ + "\": letter " + std::to_string(i) + " '" + order_[i] +
                                  "' is not X, Y or Z");
    order_[i] = letter;
    if (i > 0 && order_[i] == order_[i - 1])
      throw std::invalid_argument("Euler order \"" + order_ + "\": axis " + letter + " twice in a row");
  }
  if (angles_.size() != order_.size())
    throw std::invalid_argument("Euler order \"" + order_ + "\" has " + std::to_string(order_.size()) + " axes but " +
                                std::to_string(angles_.size()) + " angle channels");
}

glm::dmat3 EulerRotation::evaluate(double u) const noexcept {
  glm::dmat3 r(1.0);
  // Each later rotation is about a fixed parent axis, so it multiplies from the left.
  for (std::size_t i = 0; i < order_.size(); ++i)
    r = axis_angle_matrix(euler_axis(order_[i]), angles_[i].evaluate(u)) * r;
  return r;
}

QuaternionRotation::QuaternionRotation(glm::dquat fixed, std::string timing_name) : timing(std::move(timing_name)) {
  const double length = glm::length(fixed);
  if (!std::isfinite(length) || !(length > 0.0))
    throw std::invalid_argument("a fixed rotation quaternion must be finite and non-zero");
  source_ = fixed / length;
}

QuaternionRotation::QuaternionRotation(QuaternionCurve curve, std::string timing_name)
    : timing(std::move(timing_name)), source_(std::move(curve)) {}

glm::dquat QuaternionRotation::quaternion(double u) const noexcept {
  if (const QuaternionCurve* keyed = curve()) return keyed->value(u);
  return std::get<glm::dquat>(source_);
}

QuaternionSample QuaternionRotation::sample(double u, Side side) const noexcept {
  if (const QuaternionCurve* keyed = curve()) return keyed->sample(u, side);
  return {std::get<glm::dquat>(source_), glm::dquat(0.0, 0.0, 0.0, 0.0)};
}

glm::dmat3 QuaternionRotation::evaluate(double u) const noexcept { return glm::mat3_cast(quaternion(u)); }

glm::dmat3 evaluate(const RotationChannel& rotation, double u) noexcept {
  return std::visit([u](const auto& r) { return r.evaluate(u); }, rotation);
}

const std::string& timing_of(const RotationChannel& rotation) noexcept {
  return std::visit([](const auto& r) -> const std::string& { return r.timing; }, rotation);
}

}  // namespace pace::anim
