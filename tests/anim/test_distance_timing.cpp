// Distance timings s(t): formulas at tables of hand-derived values, clamping outside the interval,
// validation, and distance-time curves that never move backwards.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <string_view>
#include <utility>
#include <vector>

#include "pace/anim/distance_timing.h"

using namespace pace::anim;

TEST_CASE("constant speed is linear over its frames and clamped outside", "[distance_timing]") {
  const DistanceTiming timing = DistanceTiming::constant_speed({10.0, 30.0});
  CHECK(timing.kind() == DistanceTimingKind::constant_speed);
  CHECK(timing.progress(10.0, 5.0) == 0.0);
  CHECK(timing.progress(15.0, 5.0) == Approx(0.25).epsilon(1e-15));
  CHECK(timing.progress(20.0, 5.0) == Approx(0.5).epsilon(1e-15));
  CHECK(timing.progress(30.0, 5.0) == 1.0);
  CHECK(timing.progress(-100.0, 5.0) == 0.0);
  CHECK(timing.progress(1e9, 5.0) == 1.0);
  CHECK(timing.progress(NAN, 5.0) == 0.0);
}

TEST_CASE("a zero-length frame interval jumps at its start", "[distance_timing]") {
  const DistanceTiming timing = DistanceTiming::sine_ease({4.0, 4.0});
  CHECK(timing.progress(3.999, 1.0) == 0.0);
  CHECK(timing.progress(4.0, 1.0) == 0.0);
  CHECK(timing.progress(4.001, 1.0) == 1.0);
}

TEST_CASE("frame intervals are validated", "[distance_timing]") {
  CHECK_THROWS_WITH(DistanceTiming::constant_speed({5.0, 1.0}), Catch::Contains("end is before start"));
  CHECK_THROWS_WITH(DistanceTiming::sine_ease({0.0, INFINITY}), Catch::Contains("not finite"));
  CHECK_THROWS_AS(DistanceTiming::parametric({NAN, 1.0}), std::invalid_argument);
}

TEST_CASE("sine ease matches (1 - cos(pi x)) / 2", "[distance_timing]") {
  const DistanceTiming timing = DistanceTiming::sine_ease({0.0, 8.0});
  // x = t / 8: hand values of (1 − cos πx) / 2.
  const std::vector<std::pair<double, double>> table{
      {0.0, 0.0}, {2.0, 0.5 - std::sqrt(0.5) / 2.0}, {4.0, 0.5}, {6.0, 0.5 + std::sqrt(0.5) / 2.0}, {8.0, 1.0}};
  for (const auto& [t, expected] : table) CHECK(timing.progress(t, 1.0) == Approx(expected).margin(1e-15));
  CHECK(timing.progress(-1.0, 1.0) == 0.0);
  CHECK(timing.progress(9.0, 1.0) == 1.0);
  // Starts and ends at rest: central differences of the progress vanish at the ends.
  CHECK(sine_ease_progress(1e-4) <= 3e-8);
}

TEST_CASE("constant-acceleration ease matches Parent's pieces", "[distance_timing]") {
  // k1 = 0.2, k2 = 0.6: v0 = 2 / 1.4. Hand values:
  //   x = 0.1: v0 x² / (2 k1)                      = (10/7)·0.01/0.4   = 1/28
  //   x = 0.4: v0 (k1/2 + x − k1)                  = (10/7)·0.3        = 3/7
  //   x = 0.8: v0 (k1/2 + k2 − k1 + d (1 − d / (2 (1 − k2)))), d = 0.2 = (10/7)·(0.5 + 0.15) = 13/14
  const DistanceTiming timing = DistanceTiming::acceleration_ease({0.0, 10.0}, 0.2, 0.6);
  CHECK(timing.kind() == DistanceTimingKind::acceleration_ease);
  CHECK(timing.progress(1.0, 1.0) == Approx(1.0 / 28.0).epsilon(1e-14));
  CHECK(timing.progress(4.0, 1.0) == Approx(3.0 / 7.0).epsilon(1e-14));
  CHECK(timing.progress(8.0, 1.0) == Approx(13.0 / 14.0).epsilon(1e-14));
  CHECK(timing.progress(10.0, 1.0) == Approx(1.0).epsilon(1e-15));
  CHECK(timing.progress(0.0, 1.0) == 0.0);

  // Speed is continuous: v0 at both joins, 0 at both ends (central differences, x units).
  const double v0 = 2.0 / 1.4, h = 1e-6;
  auto speed = [&](double x) {
    return (acceleration_ease_progress(x + h, 0.2, 0.6) - acceleration_ease_progress(x - h, 0.2, 0.6)) / (2 * h);
  };
  CHECK(speed(0.2) == Approx(v0).epsilon(1e-5));
  CHECK(speed(0.6) == Approx(v0).epsilon(1e-5));
  CHECK(speed(0.4) == Approx(v0).epsilon(1e-9));
  CHECK(speed(h) == Approx(v0 * h / 0.2).margin(1e-5));
}

TEST_CASE("constant-acceleration ease limits: no ease is constant speed, k1 = k2 is pure accelerate/decelerate",
          "[distance_timing]") {
  for (double x : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0}) {
    CHECK(acceleration_ease_progress(x, 0.0, 1.0) == Approx(x).margin(1e-15));
    // k1 = k2 = 0.5: v0 = 2, progress 2x² then 1 − 2(1 − x)².
    const double expected = x < 0.5 ? 2 * x * x : 1 - 2 * (1 - x) * (1 - x);
    CHECK(acceleration_ease_progress(x, 0.5, 0.5) == Approx(expected).margin(1e-15));
    // k1 = k2 = 0: decelerate all the way, 2x − x².
    CHECK(acceleration_ease_progress(x, 0.0, 0.0) == Approx(2 * x - x * x).margin(1e-15));
  }
}

TEST_CASE("constant-acceleration ease validates 0 <= k1 <= k2 <= 1", "[distance_timing]") {
  CHECK_THROWS_WITH(DistanceTiming::acceleration_ease({0, 1}, 0.6, 0.2), Catch::Contains("k1"));
  CHECK_THROWS_AS(DistanceTiming::acceleration_ease({0, 1}, -0.1, 0.2), std::invalid_argument);
  CHECK_THROWS_AS(DistanceTiming::acceleration_ease({0, 1}, 0.1, 1.2), std::invalid_argument);
  CHECK_THROWS_AS(DistanceTiming::acceleration_ease({0, 1}, NAN, 0.5), std::invalid_argument);
  CHECK_NOTHROW(DistanceTiming::acceleration_ease({0, 1}, 0.0, 1.0));
}

TEST_CASE("parametric timing reports linear progress of the parameter", "[distance_timing]") {
  const DistanceTiming timing = DistanceTiming::parametric({0.0, 4.0});
  CHECK(timing.is_parametric());
  CHECK(timing.progress(1.0, 123.0) == Approx(0.25).epsilon(1e-15));
}

TEST_CASE("distance-time curve passes through its knots and is clamped outside", "[distance_timing]") {
  const DistanceTiming timing = DistanceTiming::distance_curve({{0.0, 0.0}, {10.0, 0.5}, {20.0, 0.5}, {30.0, 1.0}});
  CHECK(timing.kind() == DistanceTimingKind::distance_curve);
  CHECK(timing.frames().start == 0.0);
  CHECK(timing.frames().end == 30.0);
  CHECK(timing.progress(10.0, 1.0) == Approx(0.5).epsilon(1e-15));
  CHECK(timing.progress(30.0, 1.0) == Approx(1.0).epsilon(1e-15));
  CHECK(timing.progress(-5.0, 1.0) == 0.0);
  CHECK(timing.progress(50.0, 1.0) == Approx(1.0).epsilon(1e-15));
  // A held stretch stays held: no overshoot between equal knots.
  for (double t = 10.0; t <= 20.0; t += 0.5) CHECK(timing.progress(t, 1.0) == Approx(0.5).epsilon(1e-15));
}

TEST_CASE("absolute distance-time curve divides by the path length", "[distance_timing]") {
  const DistanceTiming timing =
      DistanceTiming::distance_curve({{0.0, 0.0}, {10.0, 4.0}, {20.0, 12.0}}, DistanceUnit::absolute);
  CHECK(timing.progress(10.0, 8.0) == Approx(0.5).epsilon(1e-15));
  CHECK(timing.progress(20.0, 8.0) == 1.0);  // beyond the path: clamped to its end
  CHECK(timing.progress(20.0, 0.0) == 0.0);  // a zero-length path
}

TEST_CASE("distance-time knots that decrease are rejected naming the knot", "[distance_timing]") {
  CHECK_THROWS_WITH(DistanceTiming::distance_curve({{0, 0.0}, {1, 0.6}, {2, 0.4}}),
                    Catch::Contains("knot 2") && Catch::Contains("must not decrease"));
  CHECK_THROWS_WITH(DistanceTiming::distance_curve({{0, 0.0}, {0, 0.6}}), Catch::Contains("knot 1"));
  CHECK_THROWS_WITH(DistanceTiming::distance_curve({{0, 0.0}, {1, 1.5}}), Catch::Contains("more than 1"));
  CHECK_THROWS_WITH(DistanceTiming::distance_curve({{0, -1.0}}, DistanceUnit::absolute), Catch::Contains("negative"));
  CHECK_THROWS_AS(DistanceTiming::distance_curve({}), std::invalid_argument);
  CHECK_THROWS_AS(DistanceTiming::distance_curve({{0, NAN}}), std::invalid_argument);
}

TEST_CASE("distance-time curves from random monotone data never move backwards", "[distance_timing]") {
  std::mt19937 random(20261213);
  std::uniform_real_distribution<double> step(0.0, 1.0);
  std::bernoulli_distribution hold(0.3);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<DistanceKnot> knots;
    double t = 0.0, distance = 0.0;
    const int count = 2 + trial % 12;
    for (int i = 0; i < count; ++i) {
      knots.push_back({t, distance});
      t += 0.1 + 5.0 * step(random);
      if (!hold(random)) distance += std::pow(step(random), 3.0) * 10.0;  // uneven, sometimes held
    }
    for (DistanceKnot& knot : knots) knot.distance /= std::max(distance, 1e-300);  // fractions in [0, 1]
    knots.back().distance = std::min(knots.back().distance, 1.0);
    const DistanceTiming timing = DistanceTiming::distance_curve(knots);
    double previous = 0.0;
    for (int i = 0; i <= 4000; ++i) {
      const double time = -1.0 + (t + 2.0) * i / 4000.0;
      const double progress = timing.progress(time, 1.0);
      REQUIRE(std::isfinite(progress));
      CHECK(progress >= previous);
      CHECK(progress <= 1.0);
      previous = progress;
    }
  }
}

TEST_CASE("each timing kind has one name, and the name gives the kind back", "[distance_timing]") {
  using Kind = DistanceTimingKind;
  const std::pair<Kind, std::string_view> table[] = {{Kind::constant_speed, "constant-speed"},
                                                     {Kind::sine_ease, "sine"},
                                                     {Kind::acceleration_ease, "constant-acceleration"},
                                                     {Kind::distance_curve, "distance-time"},
                                                     {Kind::parametric, "parametric"}};
  for (const auto& [kind, name] : table) {
    CHECK(distance_timing_kind_name(kind) == name);
    CHECK(distance_timing_kind_from_name(name) == kind);
  }
  CHECK_FALSE(distance_timing_kind_from_name("ease-in-out").has_value());
  CHECK_FALSE(distance_timing_kind_from_name("sine-ease").has_value());
  CHECK(DistanceTiming::acceleration_ease({0, 1}).ease_in_end() == default_ease_fraction);
  CHECK(DistanceTiming::acceleration_ease({0, 1}).ease_out_start() == 1 - default_ease_fraction);
}

TEST_CASE("timing type and ease words are the scene format's in the order of docs/scene-format.md",
          "[distance_timing]") {
  // The words docs/scene-format.md gives a timing's "type" and ease-in-out's "ease" (sine first: the
  // default), which scene files, pace retime --timing and the Python module all take.
  const std::vector<std::string_view> types{"constant-speed", "ease-in-out", "distance-time", "parametric"};
  const std::vector<std::string_view> eases{"sine", "constant-acceleration"};
  CHECK(std::vector<std::string_view>(timing_type_names.begin(), timing_type_names.end()) == types);
  CHECK(std::vector<std::string_view>(ease_names.begin(), ease_names.end()) == eases);
}
