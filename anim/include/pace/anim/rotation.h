#pragma once
// Rotation channels: a hinge about a fixed axis, Euler angles in a given axis order, or a quaternion
// (fixed or keyed, as glTF's rotation sampler). Angles are ScalarChannels in degrees; evaluate(u)
// returns the rotation matrix (acting on column vectors).
#include <string>
#include <variant>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "pace/anim/channels.h"
#include "pace/anim/quaternion_curve.h"

namespace pace::anim {

// The unit axis an Euler order letter names: 'X', 'Y', else Z (EulerRotation checks the letters).
glm::dvec3 euler_axis(char upper_case_letter) noexcept;

// The rotation by angle_degrees about a unit axis (right-handed: counter-clockwise looking down
// the axis towards the origin).
glm::dmat3 axis_angle_matrix(glm::dvec3 unit_axis, double angle_degrees) noexcept;

class HingeRotation {
 public:
  // The axis need not be unit length; throws std::invalid_argument if it is zero or not finite.
  HingeRotation(glm::dvec3 axis, ScalarChannel angle_degrees, std::string timing = {});

  glm::dmat3 evaluate(double u) const noexcept;
  glm::dvec3 axis() const noexcept { return axis_; }  // unit length
  const ScalarChannel& angle_degrees() const noexcept { return angle_; }

  std::string timing;

 private:
  glm::dvec3 axis_;
  ScalarChannel angle_;
};

class EulerRotation {
 public:
  // order: 2 or 3 of the letters X, Y, Z (either case), no letter twice in a row ("XYZ", "ZXZ",
  // "YX"); one angle channel per letter. The rotations are applied to the object in that order
  // about the fixed parent axes: "XYZ" gives R = Rz * Ry * Rx (Maya's xyz rotate order). Throws
  // std::invalid_argument naming the bad letter or the count mismatch.
  EulerRotation(std::string order, std::vector<ScalarChannel> angles_degrees, std::string timing = {});

  glm::dmat3 evaluate(double u) const noexcept;
  const std::string& order() const noexcept { return order_; }  // upper case
  const std::vector<ScalarChannel>& angles_degrees() const noexcept { return angles_; }

  std::string timing;

 private:
  std::string order_;
  std::vector<ScalarChannel> angles_;
};

class QuaternionRotation {
 public:
  // A fixed rotation; normalised. Throws std::invalid_argument if it is zero or not finite.
  explicit QuaternionRotation(glm::dquat fixed = glm::dquat(1, 0, 0, 0), std::string timing = {});
  explicit QuaternionRotation(QuaternionCurve curve, std::string timing = {});

  glm::dquat quaternion(double u) const noexcept;               // unit
  QuaternionSample sample(double u, Side side) const noexcept;  // and d/du (zero when fixed)
  glm::dmat3 evaluate(double u) const noexcept;
  const QuaternionCurve* curve() const noexcept { return std::get_if<QuaternionCurve>(&source_); }

  std::string timing;

 private:
  std::variant<glm::dquat, QuaternionCurve> source_;
};

using RotationChannel = std::variant<HingeRotation, EulerRotation, QuaternionRotation>;

glm::dmat3 evaluate(const RotationChannel& rotation, double u) noexcept;
const std::string& timing_of(const RotationChannel& rotation) noexcept;

}  // namespace pace::anim
