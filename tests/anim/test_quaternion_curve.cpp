// Quaternion rotation curves (glTF's rotation sampler) against closed forms: slerp as a rotation
// about one axis by a fraction of the angle, axis-angle composition for general keys, the short
// way for keys of negative dot product, STEP and CUBICSPLINE values worked out by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include <glm/gtc/quaternion.hpp>

#include "pace/anim/curve.h"
#include "pace/anim/quaternion_curve.h"
#include "pace/anim/rotation.h"

using namespace pace::anim;

namespace {

constexpr double pi = std::numbers::pi;

// The rotation by `degrees` about a unit axis, written out: (sin(θ/2) axis, cos(θ/2)).
glm::dquat about(glm::dvec3 unit_axis, double degrees) {
  const double half = degrees * pi / 360.0;
  return quaternion_xyzw(std::sin(half) * unit_axis.x, std::sin(half) * unit_axis.y, std::sin(half) * unit_axis.z,
                         std::cos(half));
}

// Quaternions q and -q are the same rotation: compare up to sign.
void check_same_rotation(const glm::dquat& actual, const glm::dquat& expected, double tolerance = 1e-14) {
  const double sign = glm::dot(actual, expected) < 0 ? -1.0 : 1.0;
  INFO("actual (" << actual.x << ", " << actual.y << ", " << actual.z << ", " << actual.w << "), expected ("
                  << expected.x << ", " << expected.y << ", " << expected.z << ", " << expected.w << ")");
  CHECK(std::abs(actual.x - sign * expected.x) <= tolerance);
  CHECK(std::abs(actual.y - sign * expected.y) <= tolerance);
  CHECK(std::abs(actual.z - sign * expected.z) <= tolerance);
  CHECK(std::abs(actual.w - sign * expected.w) <= tolerance);
}

QuaternionCurve two_keys(glm::dquat a, glm::dquat b, Interpolation interpolation, double t0 = 0, double t1 = 1) {
  return QuaternionCurve({{t0, a}, {t1, b}}, interpolation);
}

const glm::dvec3 x_axis{1, 0, 0}, y_axis{0, 1, 0}, z_axis{0, 0, 1};

}  // namespace

TEST_CASE("slerp a quarter of the way is a rotation by a quarter of the angle", "[quaternion]") {
  // Identity to 90 degrees about z: at s = 0.25, 22.5 degrees about z = (0, 0, sin 11.25°, cos 11.25°).
  const glm::dquat q = slerp_shortest(glm::dquat(1, 0, 0, 0), about(z_axis, 90), 0.25);
  check_same_rotation(q, quaternion_xyzw(0, 0, 0.19509032201612825, 0.98078528040323043));
  // The same through a curve keyed at frames 10 and 30: frame 15 is a quarter of the way.
  const QuaternionCurve curve = two_keys(glm::dquat(1, 0, 0, 0), about(z_axis, 90), Interpolation::linear, 10, 30);
  check_same_rotation(curve.value(15), quaternion_xyzw(0, 0, 0.19509032201612825, 0.98078528040323043));
}

TEST_CASE("slerp between general keys is a times the fraction of the rotation from a to b", "[quaternion]") {
  // q(s) = a · exp(s · log(a⁻¹ b)): the relative rotation a⁻¹ b as axis and angle (glm's own
  // quaternion product and axis-angle, not the sine-weighted sum under test), a fraction of it.
  const glm::dquat a = about(glm::normalize(glm::dvec3(1, 2, 3)), 40);
  const glm::dquat b = about(glm::normalize(glm::dvec3(-2, 1, 0.5)), 130);
  const glm::dquat relative = glm::inverse(a) * b;
  const glm::dquat shortest = relative.w < 0 ? -relative : relative;
  const double angle = glm::angle(shortest);
  const glm::dvec3 axis = glm::axis(shortest);
  for (const double s : {0.1, 0.25, 0.5, 0.9}) {
    INFO("s = " << s);
    check_same_rotation(slerp_shortest(a, b, s), a * glm::angleAxis(s * angle, axis), 1e-13);
  }
}

TEST_CASE("keys with a negative dot product take the short way round", "[quaternion]") {
  // -q is the 90 degree turn about z too. Half way the short way is +45 degrees about z; the long
  // way would be -135 degrees.
  const glm::dquat minus_90 = -about(z_axis, 90);
  REQUIRE(glm::dot(glm::dquat(1, 0, 0, 0), minus_90) < 0);
  const QuaternionCurve curve = two_keys(glm::dquat(1, 0, 0, 0), minus_90, Interpolation::linear);
  check_same_rotation(curve.value(0.5), about(z_axis, 45));
  const glm::dmat3 m = glm::mat3_cast(curve.value(0.5));
  const double h = std::sqrt(0.5);
  CHECK(m[0][0] == Approx(h).margin(1e-15));  // x goes to (cos 45°, sin 45°, 0)
  CHECK(m[0][1] == Approx(h).margin(1e-15));
}

TEST_CASE("nearly equal keys interpolate without losing digits", "[quaternion]") {
  const glm::dquat a = about(x_axis, 10);
  const glm::dquat b = about(x_axis, 10 + 1e-9);
  check_same_rotation(slerp_shortest(a, b, 0.5), about(x_axis, 10 + 0.5e-9));
  check_same_rotation(slerp_shortest(a, a, 0.3), a);
}

TEST_CASE("a key's own time gives its value exactly, for every interpolation", "[quaternion]") {
  const std::vector<QuaternionKey> keys{{0, quaternion_xyzw(0, 0, 0, 1)},
                                        {1, quaternion_xyzw(0, 0, 1, 0)},
                                        {2.5, quaternion_xyzw(1, 0, 0, 0)},
                                        {4, quaternion_xyzw(0, 1, 0, 0)}};
  for (const Interpolation interpolation : {Interpolation::step, Interpolation::linear, Interpolation::hermite}) {
    const QuaternionCurve curve(keys, interpolation);
    for (const QuaternionKey& key : keys) {
      const glm::dquat q = curve.value(key.time);
      CHECK(q.x == key.value.x);
      CHECK(q.y == key.value.y);
      CHECK(q.z == key.value.z);
      CHECK(q.w == key.value.w);
    }
  }
}

TEST_CASE("before the first and after the last key the curve is clamped", "[quaternion]") {
  const QuaternionCurve curve = two_keys(about(y_axis, 20), about(y_axis, 80), Interpolation::linear, 5, 9);
  // Bit for bit the stored (normalised) end keys.
  const glm::dquat first = curve.keys().front().value, last = curve.keys().back().value;
  check_same_rotation(first, about(y_axis, 20));
  check_same_rotation(curve.value(-100), first, 0);
  check_same_rotation(curve.value(4.999), first, 0);
  check_same_rotation(curve.value(9.001), last, 0);
  check_same_rotation(curve.value(std::numeric_limits<double>::infinity()), last, 0);
  check_same_rotation(curve.value(std::numeric_limits<double>::quiet_NaN()), first, 0);
}

TEST_CASE("STEP holds each key until the next one's time", "[quaternion]") {
  const QuaternionCurve curve({{1, about(z_axis, 10)}, {2, about(z_axis, 50)}, {4, about(z_axis, 170)}},
                              Interpolation::step);
  check_same_rotation(curve.value(1.999999), about(z_axis, 10));
  check_same_rotation(curve.value(2), about(z_axis, 50));
  check_same_rotation(curve.value(3.5), about(z_axis, 50));
  check_same_rotation(curve.value(4), about(z_axis, 170));
}

TEST_CASE("CUBICSPLINE is the Hermite cubic on the components, tangents scaled by the interval, normalised",
          "[quaternion]") {
  // Keys at t = 0 and t = 2: identity and 180 degrees about z, (0, 0, 1, 0). With zero tangents the
  // middle is (0, 0, 0.5, 0.5) before normalising: 90 degrees about z.
  const glm::dquat identity = quaternion_xyzw(0, 0, 0, 1);
  const glm::dquat half_turn = quaternion_xyzw(0, 0, 1, 0);
  const QuaternionCurve flat({{0, identity}, {2, half_turn}}, Interpolation::hermite);
  check_same_rotation(flat.value(1), about(z_axis, 90));
  // Out-tangent (0, 0, 2, 0) per unit time at the first key. At s = 1/2: h00 = h01 = 1/2,
  // h10 = s³ − 2s² + s = 1/8, times the interval 2: (0, 0, 0.5 + 2·(1/8)·2 , 0.5) = (0, 0, 1, 0.5),
  // normalised (0, 0, 2/√5, 1/√5).
  QuaternionKey first{0, identity};
  first.out_tangent = quaternion_xyzw(0, 0, 2, 0);
  const QuaternionCurve shaped({first, {2, half_turn}}, Interpolation::hermite);
  check_same_rotation(shaped.value(1), quaternion_xyzw(0, 0, 2 / std::sqrt(5.0), 1 / std::sqrt(5.0)));
  // At s = 1/4 with an in-tangent (0, 0, 0, -1) at the second key as well: h00 = 27/32,
  // h10 = 9/64, h01 = 5/32, h11 = s³ − s² = -3/64; (0, 0, 5/32 + 2·(9/64)·2, 27/32 + 2·(−3/64)·(−1))
  // = (0, 0, 23/32, 30/32).
  QuaternionKey second{2, half_turn};
  second.in_tangent = quaternion_xyzw(0, 0, 0, -1);
  const QuaternionCurve both({first, second}, Interpolation::hermite);
  const double norm = std::sqrt(23.0 * 23.0 + 30.0 * 30.0);
  check_same_rotation(both.value(0.5), quaternion_xyzw(0, 0, 23 / norm, 30 / norm));
}

TEST_CASE("keys are normalised, bad keys are refused naming the key", "[quaternion]") {
  const QuaternionCurve curve({{0, quaternion_xyzw(0, 0, 0, 2)}}, Interpolation::linear);
  check_same_rotation(curve.value(0), quaternion_xyzw(0, 0, 0, 1), 0);
  CHECK_THROWS_WITH(QuaternionCurve({}, Interpolation::linear), Catch::Contains("at least 1"));
  CHECK_THROWS_WITH(
      QuaternionCurve({{0, quaternion_xyzw(0, 0, 0, 1)}, {1, quaternion_xyzw(0, 0, 0, 0)}}, Interpolation::linear),
      Catch::Contains("knot 1: the quaternion is zero"));
  CHECK_THROWS_WITH(
      QuaternionCurve({{1, quaternion_xyzw(0, 0, 0, 1)}, {1, quaternion_xyzw(0, 0, 0, 1)}}, Interpolation::step),
      Catch::Contains("knot 1: time 1 is not after knot 0"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(QuaternionCurve({{0, quaternion_xyzw(nan, 0, 0, 1)}}, Interpolation::linear),
                    Catch::Contains("knot 0: value.x nan is not finite"));
  CHECK_THROWS_AS(QuaternionCurve({{0, quaternion_xyzw(0, 0, 0, 1)}}, static_cast<Interpolation>(7)),
                  std::invalid_argument);
}

TEST_CASE("a quaternion rotation channel gives the rotation matrix", "[quaternion][channels]") {
  // 90 degrees about z: x -> y, y -> -x.
  const RotationChannel fixed = QuaternionRotation(quaternion_xyzw(0, 0, 3, 3));
  const glm::dmat3 m = evaluate(fixed, 0);
  const glm::dmat3 z90{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}};
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) CHECK(m[c][r] == Approx(z90[c][r]).margin(1e-15));
  const RotationChannel keyed =
      QuaternionRotation(two_keys(glm::dquat(1, 0, 0, 0), about(x_axis, 90), Interpolation::linear), "walk");
  CHECK(timing_of(keyed) == "walk");
  CHECK(evaluate(keyed, 1)[1][2] == Approx(1).margin(1e-15));  // y -> z
  CHECK_THROWS_AS(QuaternionRotation(quaternion_xyzw(0, 0, 0, 0)), std::invalid_argument);
}

TEST_CASE("a Hermite curve's last knot gives its value exactly", "[curve]") {
  // The power form p0 + s (m0 + s (c2 + s c3)) at s = 1 may round away from p1.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> number(-10, 10);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Knot> knots(2);
    knots[0] = {0, number(random), 0, number(random), SlopeRule::user, true};
    knots[1] = {0.1 + std::abs(number(random)), number(random), number(random), 0, SlopeRule::user, true};
    const Curve curve(knots);
    CHECK(curve.value(knots[1].time) == knots[1].value);
  }
}

// Derivatives (QuaternionCurve::sample), for writers of exact tangents (pace retime, pace export).
TEST_CASE("slerp's derivative is the constant angular rate about the axis", "[quaternion][derivative]") {
  // From identity to 90° about z over 4 time units: q(t) = (0, 0, sin(θ/2), cos(θ/2)), θ = (π/2) t/4,
  // so q'(t) = (π/16) (0, 0, cos(θ/2), −sin(θ/2)).
  const QuaternionCurve curve({{0.0, about({0, 0, 1}, 0)}, {4.0, about({0, 0, 1}, 90)}}, Interpolation::linear);
  for (const double t : {0.0, 1.0, 2.5, 4.0}) {
    const double half = 0.5 * (pi / 2) * t / 4;
    const QuaternionSample sample = curve.sample(t, t == 4.0 ? Side::left : Side::right);
    check_same_rotation(sample.rotation, about({0, 0, 1}, 90 * t / 4));
    check_same_rotation(sample.rate, quaternion_xyzw(0, 0, pi / 16 * std::cos(half), -pi / 16 * std::sin(half)), 1e-13);
  }
  // Outside the keys and from the outer side of the end keys the curve is still.
  CHECK(curve.sample(4.0, Side::right).rate == glm::dquat(0, 0, 0, 0));
  CHECK(curve.sample(0.0, Side::left).rate == glm::dquat(0, 0, 0, 0));
  CHECK(curve.sample(-1.0, Side::right).rate == glm::dquat(0, 0, 0, 0));
}

TEST_CASE("the normalised cubic's derivative, worked out by hand", "[quaternion][derivative]") {
  // Identity at t = 0 to 180° about z at t = 1, zero tangents: p(s) = (0, 0, h(s), 1 − h(s)) with
  // h = 3s² − 2s³. At s = ½: p = (0, 0, ½, ½), |p| = 1/√2, p' = (0, 0, 3/2, −3/2) ⊥ p, so
  // q' = p' / |p| = (0, 0, 3/√2, −3/√2).
  const QuaternionCurve curve({{0.0, quaternion_xyzw(0, 0, 0, 1)}, {1.0, quaternion_xyzw(0, 0, 1, 0)}},
                              Interpolation::hermite);
  const QuaternionSample sample = curve.sample(0.5, Side::right);
  check_same_rotation(sample.rotation, quaternion_xyzw(0, 0, std::sqrt(0.5), std::sqrt(0.5)));
  check_same_rotation(sample.rate, quaternion_xyzw(0, 0, 3 / std::sqrt(2.0), -3 / std::sqrt(2.0)), 1e-13);
  // Over an interval of 2 the same shape takes twice as long: half the rate.
  const QuaternionCurve slower({{0.0, quaternion_xyzw(0, 0, 0, 1)}, {2.0, quaternion_xyzw(0, 0, 1, 0)}},
                               Interpolation::hermite);
  check_same_rotation(slower.sample(1.0, Side::left).rate,
                      quaternion_xyzw(0, 0, 1.5 / std::sqrt(2.0), -1.5 / std::sqrt(2.0)), 1e-13);
}

TEST_CASE("STEP is still, and from the left of a key holds the key before", "[quaternion][derivative]") {
  const glm::dquat a = about({1, 0, 0}, 30), b = about({1, 0, 0}, 60), c = about({1, 0, 0}, 90);
  const QuaternionCurve curve({{0.0, a}, {1.0, b}, {2.0, c}}, Interpolation::step);
  check_same_rotation(curve.sample(1.0, Side::left).rotation, a);
  check_same_rotation(curve.sample(1.0, Side::right).rotation, b);
  check_same_rotation(curve.sample(2.0, Side::left).rotation, b);
  CHECK(curve.sample(1.5, Side::right).rate == glm::dquat(0, 0, 0, 0));
  // Through the rotation channel, as export and retime read it.
  const QuaternionRotation channel(curve);
  check_same_rotation(channel.sample(1.0, Side::left).rotation, a);
}
