#include "pace/anim/rotation_rate.h"

#include <cmath>
#include <variant>

#include <glm/trigonometric.hpp>

namespace pace::anim {
namespace {

// The hinge about unit axis a by the angle channel's value at u (degrees), and its u-derivative.
QuaternionSample hinge_quaternion(glm::dvec3 a, const ScalarChannel& angle_degrees, double u, Side side) noexcept {
  const CurveSample angle = angle_degrees.evaluate(u, side);
  const double half = 0.5 * glm::radians(angle.value);
  const double half_rate = 0.5 * glm::radians(angle.slope);  // d(θ/2)/du
  const double c = std::cos(half);
  const double s = std::sin(half);
  // glm::dquat(w, x, y, z)
  return {glm::dquat(c, s * a.x, s * a.y, s * a.z),
          glm::dquat(-s * half_rate, c * half_rate * a.x, c * half_rate * a.y, c * half_rate * a.z)};
}

QuaternionSample euler_quaternion(const EulerRotation& euler, double u, Side side) noexcept {
  // Each later rotation is about a fixed parent axis, so it multiplies from the left:
  // q = q_n ⋯ q_1 and (q_k P)' = q_k' P + q_k P'.
  QuaternionSample product{glm::dquat(1.0, 0.0, 0.0, 0.0), glm::dquat(0.0, 0.0, 0.0, 0.0)};
  for (std::size_t i = 0; i < euler.order().size(); ++i) {
    const QuaternionSample factor = hinge_quaternion(euler_axis(euler.order()[i]), euler.angles_degrees()[i], u, side);
    product = {factor.rotation * product.rotation, factor.rate * product.rotation + factor.rotation * product.rate};
  }
  return product;
}

// One overload per kind of rotation channel: a new kind fails to compile here until it has one.
struct QuaternionOf {
  double u;
  Side side;
  QuaternionSample operator()(const HingeRotation& hinge) const noexcept {
    return hinge_quaternion(hinge.axis(), hinge.angle_degrees(), u, side);
  }
  QuaternionSample operator()(const EulerRotation& euler) const noexcept { return euler_quaternion(euler, u, side); }
  QuaternionSample operator()(const QuaternionRotation& keyed) const noexcept { return keyed.sample(u, side); }
};

}  // namespace

QuaternionSample evaluate_quaternion(const RotationChannel& rotation, double u, Side side) noexcept {
  return std::visit(QuaternionOf{u, side}, rotation);
}

glm::dquat quaternion_rate(glm::dquat rotation, glm::dvec3 omega) noexcept {
  const glm::dquat product = glm::dquat(0.0, omega.x, omega.y, omega.z) * rotation;
  return {0.5 * product.w, 0.5 * product.x, 0.5 * product.y, 0.5 * product.z};
}

glm::dvec3 angular_velocity(const glm::dmat3& rotation, const glm::dmat3& rotation_rate) noexcept {
  const glm::dmat3 w = rotation_rate * glm::transpose(rotation);  // [ω]×, glm indexes [column][row]
  // [ω]× = [[0, −z, y], [z, 0, −x], [−y, x, 0]]; average the two copies of each component.
  return {0.5 * (w[1][2] - w[2][1]), 0.5 * (w[2][0] - w[0][2]), 0.5 * (w[0][1] - w[1][0])};
}

}  // namespace pace::anim
