// One-sided derivatives for keyframe writers: curves at kinks and steps, timing rates against their
// hand-differentiated formulas, the arc-length table's du/ds against 1/|x'(u)|, and a path motion's
// velocity against closed forms and central differences of its own positions.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "pace/anim/arc_length.h"
#include "pace/anim/curve.h"
#include "pace/anim/distance_timing.h"
#include "pace/anim/path_arc_length.h"
#include "pace/anim/position_motion.h"
#include "pace/anim/timing.h"

using namespace pace::anim;
using std::numbers::pi;

namespace {

Knot knot(double time, double value, Interpolation interpolation = Interpolation::hermite) {
  Knot k;
  k.time = time;
  k.value = value;
  k.rule = SlopeRule::linear;
  k.interpolation = interpolation;
  return k;
}

}  // namespace

TEST_CASE("a linear curve has the slope of the segment on each side of a knot", "[one_sided]") {
  // (0, 0) – (1, 2) – (3, 2): slope 2, then 0; held outside.
  const Curve curve = Curve::from_values(std::vector{0.0, 1.0, 3.0}, std::vector{0.0, 2.0, 2.0}, SlopeRule::linear,
                                         Interpolation::linear);
  CHECK(curve.evaluate(1.0, Side::left).slope == Approx(2.0));
  CHECK(curve.evaluate(1.0, Side::right).slope == Approx(0.0).margin(1e-15));
  CHECK(curve.evaluate(1.0, Side::left).value == Approx(2.0));
  CHECK(curve.evaluate(0.0, Side::left).slope == 0.0);  // held before the first knot
  CHECK(curve.evaluate(0.0, Side::right).slope == Approx(2.0));
  CHECK(curve.evaluate(3.0, Side::right).slope == 0.0);
  CHECK(curve.evaluate(0.5, Side::left).slope == curve.evaluate(0.5).slope);
  CHECK(curve.evaluate(0.5, Side::right).value == curve.evaluate(0.5).value);
}

TEST_CASE("a broken user knot gives its in-slope on the left and its out-slope on the right", "[one_sided]") {
  std::vector<Knot> knots{knot(0, 0), knot(1, 1), knot(2, 0)};
  for (Knot& k : knots) k.rule = SlopeRule::user;
  knots[1].in_slope = 3.0;
  knots[1].out_slope = -1.0;
  knots[1].broken = true;
  const Curve curve(knots);
  CHECK(curve.evaluate(1.0, Side::left).slope == Approx(3.0));
  CHECK(curve.evaluate(1.0, Side::right).slope == Approx(-1.0));
}

TEST_CASE("a step segment's value is its left or right limit at its end", "[one_sided]") {
  const Curve curve(std::vector{knot(0, 5, Interpolation::step), knot(2, 7, Interpolation::step), knot(4, 9)});
  CHECK(curve.evaluate(2.0, Side::left).value == 5.0);
  CHECK(curve.evaluate(2.0, Side::right).value == 7.0);
  CHECK(curve.evaluate(2.0).value == 7.0);
  CHECK(curve.evaluate(1.0, Side::left).slope == 0.0);
}

TEST_CASE("a timing curve's du/dt is its slope, the identity's is 1", "[one_sided]") {
  CHECK(ParameterTiming::identity().parameter_rate(7.0, Side::left) == 1.0);
  const ParameterTiming timing(Curve::from_values(std::vector{1.0, 11.0, 21.0}, std::vector{1.0, 21.0, 26.0},
                                                  SlopeRule::linear, Interpolation::linear));
  CHECK(timing.parameter_rate(11.0, Side::left) == Approx(2.0));
  CHECK(timing.parameter_rate(11.0, Side::right) == Approx(0.5));
}

TEST_CASE("constant-speed rate is 1/duration inside and 0 outside, one-sided at the ends", "[one_sided]") {
  const DistanceTiming timing = DistanceTiming::constant_speed({10.0, 30.0});
  CHECK(timing.progress_rate(20.0, 1.0, Side::left) == Approx(1.0 / 20.0));
  CHECK(timing.progress_rate(10.0, 1.0, Side::left) == 0.0);
  CHECK(timing.progress_rate(10.0, 1.0, Side::right) == Approx(1.0 / 20.0));
  CHECK(timing.progress_rate(30.0, 1.0, Side::left) == Approx(1.0 / 20.0));
  CHECK(timing.progress_rate(30.0, 1.0, Side::right) == 0.0);
  CHECK(timing.progress_rate(5.0, 1.0, Side::right) == 0.0);
  CHECK(DistanceTiming::constant_speed({4.0, 4.0}).progress_rate(4.0, 1.0, Side::right) == 0.0);  // a jump
}

TEST_CASE("sine and constant-acceleration ease rates match their hand derivatives", "[one_sided]") {
  // sine: d/dt (1 − cos(π x))/2 = π/2 sin(π x) / D.
  const DistanceTiming sine = DistanceTiming::sine_ease({0.0, 8.0});
  CHECK(sine.progress_rate(2.0, 1.0, Side::left) == Approx(0.5 * pi * std::sin(pi / 4.0) / 8.0).epsilon(1e-14));
  CHECK(sine.progress_rate(0.0, 1.0, Side::right) == Approx(0.0).margin(1e-17));
  // k1 = 0.2, k2 = 0.7: v0 = 2 / (1 + k2 − k1) = 4/3; speed v0 x / k1, v0, v0 (1 − x) / (1 − k2).
  const DistanceTiming ease = DistanceTiming::acceleration_ease({0.0, 10.0}, 0.2, 0.7);
  const double v0 = 4.0 / 3.0;
  CHECK(ease.progress_rate(1.0, 1.0, Side::right) == Approx(v0 * 0.5 / 10.0).epsilon(1e-14));
  CHECK(ease.progress_rate(5.0, 1.0, Side::right) == Approx(v0 / 10.0).epsilon(1e-14));
  CHECK(ease.progress_rate(8.5, 1.0, Side::left) == Approx(v0 * 0.5 / 10.0).epsilon(1e-14));
  CHECK(ease.progress_rate(2.0, 1.0, Side::left) == Approx(v0 / 10.0).epsilon(1e-14));  // continuous at k1
}

TEST_CASE("every timing's rate agrees with central differences of its progress", "[one_sided]") {
  const std::vector<DistanceTiming> timings{
      DistanceTiming::constant_speed({1.0, 48.0}),
      DistanceTiming::sine_ease({1.0, 48.0}),
      DistanceTiming::acceleration_ease({1.0, 48.0}, 0.3, 0.6),
      DistanceTiming::parametric({1.0, 48.0}),
      DistanceTiming::distance_curve({{1, 0}, {10, 0.1}, {30, 0.8}, {48, 1}}),
      DistanceTiming::distance_curve({{1, 0}, {20, 3}, {48, 5}}, DistanceUnit::absolute)};
  const double length = 5.0;
  const double h = 1e-5;
  for (const DistanceTiming& timing : timings) {
    for (double t = 1.37; t < 48.0; t += 2.1) {
      const double difference = (timing.progress(t + h, length) - timing.progress(t - h, length)) / (2.0 * h);
      CHECK(timing.progress_rate(t, length, Side::left) == Approx(difference).margin(1e-9));
      CHECK(timing.progress_rate(t, length, Side::right) == Approx(difference).margin(1e-9));
    }
  }
}

TEST_CASE("a distance-time curve's rate is its slope, per length when absolute", "[one_sided]") {
  // Two knots: monotone slopes are the secant, the curve is a line.
  CHECK(DistanceTiming::distance_curve({{0, 0}, {10, 1}}).progress_rate(4.0, 7.0, Side::left) == Approx(0.1));
  CHECK(DistanceTiming::distance_curve({{0, 0}, {10, 2}}, DistanceUnit::absolute).progress_rate(4.0, 4.0, Side::left) ==
        Approx(0.05));
  // Clamped at the whole length: beyond it nothing moves.
  const DistanceTiming beyond = DistanceTiming::distance_curve({{0, 0}, {10, 8}}, DistanceUnit::absolute);
  CHECK(beyond.progress_rate(6.0, 4.0, Side::left) == 0.0);
}

TEST_CASE("the table's du/ds is 1/|x'(u)| at every distance", "[one_sided][arc_length]") {
  // A straight line with uneven parameter speed: Catmull-Rom through 0, 1, 3 on x at u = 0, 1, 2.
  const Path path = Path::catmull_rom({{0, 0, 0}, {1, 0, 0}, {3, 0, 0}});
  const ArcLengthTable table = measure_arc_length(path);
  for (double s = 0.05; s < 3.0; s += 0.173) {
    const double u = table.parameter_at_length(s);
    const double exact = 1.0 / glm::length(path.derivative(u));
    CHECK(table.parameter_slope_at_length(s, Side::left) == Approx(exact).epsilon(1e-6));
    CHECK(table.parameter_slope_at_length(s, Side::right) == Approx(exact).epsilon(1e-6));
  }
  CHECK(table.parameter_slope_at_length(0.0, Side::left) == 0.0);
  CHECK(table.parameter_slope_at_length(0.0, Side::right) == Approx(1.0).epsilon(1e-6));  // |x'(0)| = 1
  CHECK(table.parameter_slope_at_length(3.0, Side::left) == Approx(0.5).epsilon(1e-6));   // |x'(2)| = 2
  CHECK(table.parameter_slope_at_length(3.0, Side::right) == 0.0);
}

TEST_CASE("a path motion at constant speed has velocity L/D along a straight path", "[one_sided][position_motion]") {
  // Uneven points on a line (x' = 1, 1.25, 1.5 at u = 0, 1, 2; never backwards): the parameter
  // speed varies, the timed speed must not. L = 2.5 over 20 frames.
  const Path line = Path::catmull_rom({{0, 0, 0}, {1, 0, 0}, {2.5, 0, 0}});
  const PositionMotion motion(line, DistanceTiming::constant_speed({0.0, 20.0}));
  for (double t = 0.5; t < 20.0; t += 1.3) {
    const glm::dvec3 v = motion.velocity(t, Side::left);
    CHECK(v.x == Approx(0.125).epsilon(1e-6));  // the table's slope is within ~1e-6 of 1/|x'(u)|
    CHECK(v.y == 0.0);
  }
  CHECK(motion.velocity(0.0, Side::left).x == 0.0);
  CHECK(motion.velocity(0.0, Side::right).x == Approx(0.125).epsilon(1e-7));
  CHECK(motion.velocity(20.0, Side::right).x == 0.0);
  // Sine ease: v = L · π/2 sin(π x) / D.
  const PositionMotion eased(line, DistanceTiming::sine_ease({0.0, 20.0}));
  CHECK(eased.velocity(5.0, Side::right).x == Approx(2.5 * 0.5 * pi * std::sin(pi / 4.0) / 20.0).epsilon(1e-7));
}

TEST_CASE("a path motion's velocity agrees with central differences of its positions", "[one_sided][position_motion]") {
  const Path curved = Path::catmull_rom({{0, 0, 0}, {0.02, 0.01, 0}, {3, 1, 0}, {3.3, 1.2, 0.1}, {10, -2, 1}});
  const std::vector<DistanceTiming> timings{DistanceTiming::constant_speed({1.0, 48.0}),
                                            DistanceTiming::acceleration_ease({1.0, 48.0}, 0.25, 0.75),
                                            DistanceTiming::parametric({1.0, 48.0})};
  const double h = 1e-5;
  for (const DistanceTiming& timing : timings) {
    const PositionMotion motion(curved, timing);
    for (double t = 1.5; t < 48.0; t += 1.9) {
      const glm::dvec3 difference = (motion.position(t + h) - motion.position(t - h)) / (2.0 * h);
      const glm::dvec3 v = motion.velocity(t, Side::right);
      CHECK(glm::length(v - difference) <= 1e-7 * (1.0 + glm::length(difference)));
    }
  }
}
