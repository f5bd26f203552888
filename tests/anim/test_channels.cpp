// Channels and rotations: constants and curves, per-axis vectors, hinge and Euler rotations
// against hand-built matrices.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>

#include <glm/matrix.hpp>

#include "pace/anim/channels.h"
#include "pace/anim/rotation.h"

using namespace pace::anim;

namespace {

Curve ramp(double from, double to) {
  return Curve::from_values(std::vector<double>{0.0, 10.0}, std::vector<double>{from, to}, SlopeRule::catmull_rom,
                            Interpolation::linear);
}

void check_matrix(const glm::dmat3& actual, const glm::dmat3& expected) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) CHECK(actual[c][r] == Approx(expected[c][r]).margin(1e-14));
}

// Rotation about z by 90 degrees: x -> y, y -> -x (columns are images of the basis vectors).
const glm::dmat3 z90{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}};
const glm::dmat3 x90{{1, 0, 0}, {0, 0, 1}, {0, -1, 0}};  // y -> z, z -> -y

}  // namespace

TEST_CASE("a scalar channel is a constant or follows its curve", "[channels]") {
  const ScalarChannel constant(2.5);
  CHECK(constant.is_constant());
  CHECK(constant.evaluate(-100.0) == 2.5);
  const ScalarChannel moving(ramp(0.0, 5.0), "walk");
  CHECK_FALSE(moving.is_constant());
  CHECK(moving.timing == "walk");
  CHECK(moving.evaluate(4.0) == Approx(2.0));
  CHECK(moving.evaluate(std::numeric_limits<double>::quiet_NaN()) == 0.0);
  CHECK_THROWS_AS(ScalarChannel(std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST_CASE("a vector channel evaluates its three components at the same u", "[channels]") {
  const Vec3Channel scale(ScalarChannel(1.0), ScalarChannel(ramp(1.0, 3.0)), ScalarChannel(ramp(2.0, 0.0)), "pulse");
  CHECK(scale.timing == "pulse");
  const glm::dvec3 v = scale.evaluate(5.0);
  CHECK(v.x == 1.0);
  CHECK(v.y == Approx(2.0));
  CHECK(v.z == Approx(1.0));
  const Vec3Channel colour(glm::dvec3(0.2, 0.4, 0.6));
  CHECK(colour.evaluate(3.0) == glm::dvec3(0.2, 0.4, 0.6));
  CHECK(colour.timing.empty());
}

TEST_CASE("a hinge rotation turns about its axis by the curve's angle", "[rotation]") {
  const HingeRotation hinge({0, 0, 2}, ScalarChannel(ramp(0.0, 180.0)), "door");
  CHECK(hinge.axis() == glm::dvec3(0, 0, 1));
  check_matrix(hinge.evaluate(5.0), z90);  // 90 degrees at u = 5
  check_matrix(hinge.evaluate(0.0), glm::dmat3(1.0));
  // About a diagonal axis by 120 degrees the basis vectors cycle: x -> y -> z -> x.
  const HingeRotation diagonal({1, 1, 1}, ScalarChannel(120.0));
  check_matrix(diagonal.evaluate(0.0), glm::dmat3{{0, 1, 0}, {0, 0, 1}, {1, 0, 0}});
  CHECK_THROWS_AS(HingeRotation({0, 0, 0}, ScalarChannel(1.0)), std::invalid_argument);
}

TEST_CASE("Euler rotations apply their axes in order about fixed axes", "[rotation]") {
  std::vector<ScalarChannel> angles{ScalarChannel(90.0), ScalarChannel(0.0), ScalarChannel(90.0)};
  const EulerRotation xyz("xyz", angles);
  CHECK(xyz.order() == "XYZ");
  check_matrix(xyz.evaluate(0.0), z90 * x90);  // X first, then Z: R = Rz Ry Rx
  const EulerRotation zyx("ZYX", angles);
  check_matrix(zyx.evaluate(0.0), x90 * z90);
  // The two orders differ: rotations do not commute.
  CHECK(std::abs(xyz.evaluate(0.0)[0][1] - zyx.evaluate(0.0)[0][1]) > 0.5);
  const EulerRotation two("ZX", {ScalarChannel(90.0), ScalarChannel(90.0)});
  check_matrix(two.evaluate(0.0), x90 * z90);
}

TEST_CASE("every Euler rotation is orthonormal with determinant one", "[rotation]") {
  const EulerRotation r("ZXZ", {ScalarChannel(ramp(0, 77)), ScalarChannel(ramp(10, -40)), ScalarChannel(ramp(5, 300))});
  for (double u = 0.0; u <= 10.0; u += 0.5) {
    const glm::dmat3 m = r.evaluate(u);
    check_matrix(glm::transpose(m) * m, glm::dmat3(1.0));
    CHECK(glm::determinant(m) == Approx(1.0));
  }
}

TEST_CASE("bad Euler orders throw std::invalid_argument naming the problem", "[rotation]") {
  const auto message = [](std::string order, std::size_t angles) -> std::string {
    try {
      EulerRotation r(order, std::vector<ScalarChannel>(angles, ScalarChannel(0.0)));
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no exception)";
  };
  CHECK(message("XWZ", 3) == "Euler order \"XWZ\": letter 1 'W' is not X, Y or Z");
  CHECK(message("XXY", 3) == "Euler order \"XXY\": axis X twice in a row");
  CHECK(message("X", 1) == "Euler order \"X\" must have 2 or 3 axes");
  CHECK(message("XYZW", 4) == "Euler order \"XYZW\" must have 2 or 3 axes");
  CHECK(message("XY", 3) == "Euler order \"XY\" has 2 axes but 3 angle channels");
}

TEST_CASE("a rotation channel is either kind and reports its timing", "[rotation]") {
  const RotationChannel hinge = HingeRotation({0, 0, 1}, ScalarChannel(90.0), "swing");
  const RotationChannel euler = EulerRotation("XY", {ScalarChannel(90.0), ScalarChannel(0.0)});
  check_matrix(evaluate(hinge, 0.0), z90);
  check_matrix(evaluate(euler, 0.0), x90);
  CHECK(timing_of(hinge) == "swing");
  CHECK(timing_of(euler).empty());
}
