// The retime warp w(t) = τ(s(t)) and w'(t) against closed forms: trajectories whose arc length
// s(τ) inverts by hand (a straight line at uneven parameter speed, a circle swept at φ = τ²),
// under every distance timing, and a trajectory known only by samples.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "pace/anim/time_warp.h"

using namespace pace::anim;
using std::numbers::pi;

namespace {

// x(τ) = (a τ + b τ², 0, 0) on [0, 2]: s(τ) = a τ + b τ², τ(s) = (−a + √(a² + 4 b s)) / 2b,
// dτ/ds = 1 / (a + 2 b τ).
constexpr double a = 1.0, b = 2.0;
Trajectory uneven_line() {
  return {[](double tau) { return glm::dvec3(a * tau + b * tau * tau, 0, 0); },
          [](double tau) { return glm::dvec3(a + 2.0 * b * tau, 0, 0); },
          {0.0, 2.0}};
}
double line_tau(double s) { return (-a + std::sqrt(a * a + 4.0 * b * s)) / (2.0 * b); }

// A circle of radius R swept at φ = τ² for τ in [0.5, 2]: s(τ) = R (τ² − ¼), τ(s) = √(s/R + ¼).
constexpr double radius = 3.0;
Trajectory quadratic_circle() {
  return {[](double tau) { return radius * glm::dvec3(std::cos(tau * tau), std::sin(tau * tau), 0); },
          [](double tau) { return radius * 2.0 * tau * glm::dvec3(-std::sin(tau * tau), std::cos(tau * tau), 0); },
          {0.5, 1.0, 1.5, 2.0}};
}
double circle_tau(double s) { return std::sqrt(s / radius + 0.25); }

}  // namespace

TEST_CASE("constant speed on a straight line with uneven parametrisation", "[time_warp]") {
  const TimeWarp warp(uneven_line(), DistanceTiming::constant_speed({10.0, 30.0}));
  const double length = a * 2.0 + b * 4.0;  // s(2) = 10
  CHECK(warp.length() == Approx(length).epsilon(1e-12));
  for (double t = 10.0; t <= 30.0; t += 0.75) {
    const double s = length * (t - 10.0) / 20.0;
    const double tau = line_tau(s);
    CHECK(warp.distance(t) == Approx(s).margin(1e-12));
    CHECK(warp.warp(t) == Approx(tau).margin(1e-9));
    // w' = dτ/ds · ds/dt = (L / 20) / (a + 2 b τ)
    CHECK(warp.warp_rate(t, Side::right) == Approx((length / 20.0) / (a + 2.0 * b * tau)).epsilon(1e-6));
  }
  CHECK(warp.warp(0.0) == 0.0);  // held before the interval
  CHECK(warp.warp(99.0) == 2.0);
  CHECK(warp.warp_rate(10.0, Side::left) == 0.0);
  CHECK(warp.warp_rate(10.0, Side::right) == Approx((length / 20.0) / a).epsilon(1e-6));
  CHECK(warp.warp_rate(30.0, Side::right) == 0.0);
}

TEST_CASE("every timing on a circle swept at uneven angular speed", "[time_warp]") {
  const double length = radius * (4.0 - 0.25);
  struct Case {
    DistanceTiming timing;
    double (*progress)(double x);
    double (*rate)(double x);  // d progress / dx
  };
  const std::vector<Case> cases{
      {DistanceTiming::constant_speed({1.0, 49.0}), [](double x) { return x; }, [](double) { return 1.0; }},
      {DistanceTiming::sine_ease({1.0, 49.0}), [](double x) { return 0.5 * (1.0 - std::cos(pi * x)); },
       [](double x) { return 0.5 * pi * std::sin(pi * x); }},
      // k1 = k2 = 0.5: v0 = 2, progress 2x² then 1 − 2(1 − x)².
      {DistanceTiming::acceleration_ease({1.0, 49.0}, 0.5, 0.5),
       [](double x) { return x < 0.5 ? 2.0 * x * x : 1.0 - 2.0 * (1.0 - x) * (1.0 - x); },
       [](double x) { return x < 0.5 ? 4.0 * x : 4.0 * (1.0 - x); }},
  };
  for (const Case& c : cases) {
    const TimeWarp warp(quadratic_circle(), c.timing);
    CHECK(warp.length() == Approx(length).epsilon(1e-10));
    for (double t = 1.0; t <= 49.0; t += 1.0) {
      const double x = (t - 1.0) / 48.0;
      const double tau = circle_tau(length * c.progress(x));
      CHECK(warp.warp(t) == Approx(tau).margin(1e-9));
      // dτ/ds = 1 / (2 R τ)
      const double rate = length * c.rate(x) / 48.0 / (2.0 * radius * tau);
      // Inside the interval both sides agree; at its ends the side within it carries the rate.
      const Side side = t < 49.0 ? Side::right : Side::left;
      CHECK(warp.warp_rate(t, side) == Approx(rate).margin(1e-7 * (1.0 + rate)));
    }
  }
}

TEST_CASE("distance-time knots warp by fractions or absolute distances", "[time_warp]") {
  const double length = a * 2.0 + b * 4.0;
  // Two knots: a line in time, 0 → 0.6 of the length over frames 0..12.
  const TimeWarp fraction(uneven_line(), DistanceTiming::distance_curve({{0, 0}, {12, 0.6}}));
  CHECK(fraction.warp(6.0) == Approx(line_tau(0.3 * length)).margin(1e-9));
  CHECK(fraction.warp(12.0) == Approx(line_tau(0.6 * length)).margin(1e-9));
  const TimeWarp absolute(uneven_line(), DistanceTiming::distance_curve({{0, 0}, {12, 4.0}}, DistanceUnit::absolute));
  CHECK(absolute.warp(3.0) == Approx(line_tau(1.0)).margin(1e-9));
  CHECK(absolute.warp_rate(3.0, Side::left) == Approx((4.0 / 12.0) / (a + 2.0 * b * line_tau(1.0))).epsilon(1e-6));
}

TEST_CASE("a parametric timing shows the original time linearly", "[time_warp]") {
  const TimeWarp warp(uneven_line(), DistanceTiming::parametric({0.0, 8.0}));
  CHECK(warp.warp(2.0) == Approx(0.5));
  CHECK(warp.warp_rate(2.0, Side::left) == Approx(0.25));
}

TEST_CASE("a trajectory known by samples warps to even steps", "[time_warp]") {
  // Samples of x = 3τ at uneven times lie on one line; the Catmull-Rom through them is that line
  // with uneven parameter speed, so constant speed must give τ = s / 3 exactly.
  const std::vector<double> times{0.0, 0.3, 1.5, 1.7, 4.0};
  std::vector<glm::dvec3> positions;
  for (const double tau : times) positions.push_back({3.0 * tau, 0.0, 0.0});
  const TimeWarp warp(trajectory_through_samples(times, positions), DistanceTiming::constant_speed({0.0, 10.0}));
  CHECK(warp.length() == Approx(12.0).epsilon(1e-9));
  for (double t = 0.0; t <= 10.0; t += 0.5) {
    const glm::dvec3 x = warp.trajectory().position(warp.warp(t));
    CHECK(x.x == Approx(1.2 * t).margin(1e-8));
  }
}

TEST_CASE("trajectories that cannot be warped are refused", "[time_warp]") {
  Trajectory still{[](double) { return glm::dvec3(1, 2, 3); }, [](double) { return glm::dvec3(0.0); }, {0.0, 1.0}};
  CHECK_THROWS_WITH(TimeWarp(still, DistanceTiming::constant_speed({0.0, 1.0})), Catch::Contains("does not move"));
  Trajectory one_break = uneven_line();
  one_break.breaks = {0.0};
  CHECK_THROWS_WITH(TimeWarp(one_break, DistanceTiming::constant_speed({0.0, 1.0})), Catch::Contains("at least 2"));
  Trajectory no_velocity = uneven_line();
  no_velocity.velocity = nullptr;
  CHECK_THROWS_AS(TimeWarp(no_velocity, DistanceTiming::constant_speed({0.0, 1.0})), std::invalid_argument);
}
