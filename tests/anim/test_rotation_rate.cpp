// Rotation channels as quaternions with exact derivatives: the hinge against its closed form, the
// same rotation as the channel's matrix, Euler products against central differences, and the
// angular-velocity form q' = ½ (0, ω) q against a turning hinge.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "pace/anim/rotation.h"
#include "pace/anim/rotation_rate.h"

using namespace pace::anim;
using std::numbers::pi;

namespace {

ScalarChannel line(double u0, double a0, double u1, double a1) {
  return ScalarChannel(
      Curve::from_values(std::vector{u0, u1}, std::vector{a0, a1}, SlopeRule::linear, Interpolation::linear));
}

double distance(const glm::dquat& a, const glm::dquat& b) {
  return std::sqrt((a.w - b.w) * (a.w - b.w) + (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

// Same rotation: q and −q are one rotation; compare the matrices.
double matrix_difference(const glm::dmat3& a, const glm::dmat3& b) {
  double worst = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
  return worst;
}

}  // namespace

TEST_CASE("a hinge's quaternion and its derivative are the closed forms", "[rotation_rate]") {
  // 0 → 90 degrees about z over u in [0, 1]: θ' = 90 °/u; at u = 0.5, θ = 45°.
  const RotationChannel hinge = HingeRotation({0, 0, 2}, line(0.0, 0.0, 1.0, 90.0));
  const QuaternionSample q = evaluate_quaternion(hinge, 0.5, Side::right);
  const double half = pi / 8.0;
  const double half_rate = 0.5 * 90.0 * pi / 180.0;
  CHECK(q.rotation.w == Approx(std::cos(half)).epsilon(1e-15));
  CHECK(q.rotation.z == Approx(std::sin(half)).epsilon(1e-15));
  CHECK(q.rotation.x == 0.0);
  CHECK(q.rate.w == Approx(-std::sin(half) * half_rate).epsilon(1e-14));
  CHECK(q.rate.z == Approx(std::cos(half) * half_rate).epsilon(1e-14));
}

TEST_CASE("quaternions are the same rotations as the channels' matrices", "[rotation_rate]") {
  const std::vector<RotationChannel> rotations{
      HingeRotation({1, 2, -0.5}, line(0.0, -30.0, 1.0, 250.0)),
      EulerRotation("XYZ", {line(0.0, 10.0, 1.0, 80.0), line(0.0, -40.0, 1.0, 20.0), line(0.0, 0.0, 1.0, 300.0)}),
      EulerRotation("ZX", {line(0.0, 30.0, 1.0, -35.0), ScalarChannel(25.0)}),
      EulerRotation("ZXZ", {line(0.0, 5.0, 1.0, 95.0), line(0.0, 70.0, 1.0, 10.0), line(0.0, -20.0, 1.0, 40.0)})};
  for (const RotationChannel& rotation : rotations) {
    for (double u = 0.0; u <= 1.0; u += 0.125) {
      const QuaternionSample q = evaluate_quaternion(rotation, u, Side::right);
      CHECK(glm::length(q.rotation) == Approx(1.0).epsilon(1e-14));
      CHECK(matrix_difference(glm::mat3_cast(q.rotation), evaluate(rotation, u)) <= 1e-14);
    }
  }
}

TEST_CASE("Euler quaternion derivatives agree with central differences", "[rotation_rate]") {
  const RotationChannel euler =
      EulerRotation("XYZ", {line(0.0, 10.0, 1.0, 80.0), line(0.0, -40.0, 1.0, 20.0), line(0.0, 0.0, 1.0, 300.0)});
  const double h = 1e-6;
  for (double u = 0.05; u < 0.96; u += 0.1) {
    const glm::dquat before = evaluate_quaternion(euler, u - h, Side::right).rotation;
    const glm::dquat after = evaluate_quaternion(euler, u + h, Side::right).rotation;
    const glm::dquat difference = (after - before) / (2.0 * h);
    CHECK(distance(evaluate_quaternion(euler, u, Side::right).rate, difference) <= 1e-8);
  }
}

TEST_CASE("½ (0, ω) q is a hinge's derivative, and ω comes back from R and R'", "[rotation_rate]") {
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1, -2, 0.5));
  const RotationChannel hinge = HingeRotation(axis, line(0.0, 0.0, 1.0, 180.0));
  const QuaternionSample q = evaluate_quaternion(hinge, 0.3, Side::right);
  const glm::dvec3 omega = axis * pi;  // 180 °/u in radians
  CHECK(distance(quaternion_rate(q.rotation, omega), q.rate) <= 1e-14);
  // R' = [ω]× R.
  const glm::dmat3 r = glm::mat3_cast(q.rotation);
  const glm::dmat3 skew(0, omega.z, -omega.y, -omega.z, 0, omega.x, omega.y, -omega.x, 0);  // column-major
  const glm::dvec3 back = angular_velocity(r, skew * r);
  CHECK(glm::length(back - omega) <= 1e-14);
}
