#pragma once
// Rotation channels as unit quaternions with their exact derivatives, for writers of keyframes
// whose tangents must be exact (glTF CUBICSPLINE rotation keys are quaternions with tangents).
//
// A hinge by angle θ about unit axis a is q = (cos θ/2, a sin θ/2), so dq/du = θ'/2 · (−sin θ/2,
// a cos θ/2); Euler angles are a product of hinges, q = q_n ⋯ q_1, differentiated by the product
// rule. Both are the derivative of the quaternion itself, not an approximation from samples.
// For any other rotation given as a matrix and its angular velocity ω (a look-at camera),
// quaternion_rate() gives q' = ½ (0, ω) q.

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "pace/anim/rotation.h"
#include "pace/anim/side.h"

namespace pace::anim {

struct QuaternionSample {
  glm::dquat rotation;  // unit length; the same rotation as the channel's matrix
  glm::dquat rate;      // d rotation / du, per unit of the channel's parameter
};

// The channel at u as a quaternion and its derivative, one-sided from `side` where an angle curve
// has a kink. rotation equals quat_cast(evaluate(channel, u)) up to sign and rounding.
QuaternionSample evaluate_quaternion(const RotationChannel& rotation, double u, Side side) noexcept;

// dq/dt of a rotation q turning at angular velocity ω (radians per unit time, about world axes,
// i.e. R' = [ω]× R): ½ (0, ω) q.
glm::dquat quaternion_rate(glm::dquat rotation, glm::dvec3 angular_velocity) noexcept;

// ω from a rotation matrix and its derivative: the axial vector of R' Rᵀ (skew-symmetric when R
// stays a rotation; its symmetric part, rounding, is dropped).
glm::dvec3 angular_velocity(const glm::dmat3& rotation, const glm::dmat3& rotation_rate) noexcept;

}  // namespace pace::anim
