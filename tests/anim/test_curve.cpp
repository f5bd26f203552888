// Curve evaluation: interpolation, continuity, segment kinds, extrapolation, cursor, validation.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "pace/anim/curve.h"

using namespace pace::anim;

namespace {

Curve uneven_curve(SlopeRule rule = SlopeRule::catmull_rom) {
  const std::vector<double> times{0.0, 1.0, 3.0, 3.5, 7.0};
  const std::vector<double> values{0.0, 2.0, -1.0, 4.0, 4.5};
  return Curve::from_values(times, values, rule);
}

std::string message_of_construction(std::vector<Knot> knots) {
  try {
    Curve curve(std::move(knots));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace

TEST_CASE("a curve passes through its knots for every slope rule and interpolation", "[curve]") {
  for (SlopeRule rule : {SlopeRule::catmull_rom, SlopeRule::flat, SlopeRule::linear, SlopeRule::monotone}) {
    for (Interpolation interpolation : {Interpolation::hermite, Interpolation::linear, Interpolation::step}) {
      const std::vector<double> times{-2.0, 0.5, 1.0, 4.0};
      const std::vector<double> values{3.0, -1.0, 2.5, 2.5};
      const Curve curve = Curve::from_values(times, values, rule, interpolation);
      for (std::size_t i = 0; i < times.size(); ++i) CHECK(curve.value(times[i]) == Approx(values[i]).margin(1e-14));
    }
  }
}

TEST_CASE("an unbroken knot joins its segments with equal slopes (C1)", "[curve]") {
  const Curve curve = uneven_curve();
  for (std::size_t i = 1; i + 1 < curve.size(); ++i) {
    const double t = curve.knots()[i].time;
    const double left = curve.evaluate_segment(i - 1, t).slope;
    const double right = curve.evaluate_segment(i, t).slope;
    CHECK(left == Approx(right).margin(1e-12));
  }
}

TEST_CASE("a linear segment is the straight line between its knots", "[curve]") {
  const Curve curve = Curve::from_values(std::vector<double>{1.0, 5.0}, std::vector<double>{2.0, 10.0},
                                         SlopeRule::catmull_rom, Interpolation::linear);
  // v = 2 + 2 (t - 1)
  for (double t : {1.0, 1.5, 2.0, 4.25, 5.0}) {
    CHECK(curve.value(t) == Approx(2.0 + 2.0 * (t - 1.0)).margin(1e-14));
    CHECK(curve.evaluate(t).slope == Approx(2.0));
    CHECK(curve.second_derivative(t) == 0.0);
  }
}

TEST_CASE("a step segment holds its start value until the next knot", "[curve]") {
  const Curve curve = Curve::from_values(std::vector<double>{0.0, 2.0, 3.0}, std::vector<double>{1.0, 5.0, -2.0},
                                         SlopeRule::catmull_rom, Interpolation::step);
  const struct { double t, value; } table[] = {{0.0, 1.0}, {1.999, 1.0}, {2.0, 5.0}, {2.5, 5.0}, {3.0, -2.0}};
  for (const auto& row : table) {
    CHECK(curve.value(row.t) == row.value);
    CHECK(curve.evaluate(row.t).slope == 0.0);
  }
}

TEST_CASE("a Catmull-Rom curve through points of a line is that line", "[curve]") {
  // Catmull-Rom slopes of collinear data equal the line's slope, so every segment is the line.
  const std::vector<double> times{0.0, 0.3, 1.7, 2.0, 5.0};
  std::vector<double> values;
  for (double t : times) values.push_back(1.5 - 0.75 * t);
  const Curve curve = Curve::from_values(times, values);
  for (int i = 0; i <= 100; ++i) {
    const double t = 5.0 * i / 100.0;
    CHECK(curve.value(t) == Approx(1.5 - 0.75 * t).margin(1e-13));
    CHECK(curve.evaluate(t).slope == Approx(-0.75).margin(1e-13));
    CHECK(curve.second_derivative(t) == Approx(0.0).margin(1e-12));
  }
}

TEST_CASE("held extrapolation keeps the end values with zero slope", "[curve]") {
  const Curve curve = uneven_curve();
  CHECK(curve.evaluate(-5.0).value == 0.0);
  CHECK(curve.evaluate(-5.0).slope == 0.0);
  CHECK(curve.evaluate(100.0).value == 4.5);
  CHECK(curve.evaluate(100.0).slope == 0.0);
}

TEST_CASE("linear extrapolation continues along the end slopes", "[curve]") {
  // Catmull-Rom end slopes are the one-sided secants: (2 - 0) / 1 = 2 and (4.5 - 4) / 3.5 = 1/7.
  const std::vector<double> times{0.0, 1.0, 3.0, 3.5, 7.0};
  const std::vector<double> values{0.0, 2.0, -1.0, 4.0, 4.5};
  std::vector<Knot> knots;
  for (std::size_t i = 0; i < times.size(); ++i) knots.push_back({times[i], values[i]});
  const Curve curve(knots, Extrapolation::linear, Extrapolation::linear);
  CHECK(curve.value(-3.0) == Approx(-6.0));
  CHECK(curve.evaluate(-3.0).slope == Approx(2.0));
  CHECK(curve.value(14.0) == Approx(4.5 + 7.0 / 7.0));
  CHECK(curve.evaluate(14.0).slope == Approx(1.0 / 7.0));
}

TEST_CASE("a one-knot curve is a constant", "[curve]") {
  const Curve curve(std::vector<Knot>{{2.0, 7.0}}, Extrapolation::linear, Extrapolation::linear);
  CHECK(curve.segment_count() == 0);
  for (double t : {-1e9, 0.0, 2.0, 3.0, 1e9}) {
    CHECK(curve.value(t) == 7.0);
    CHECK(curve.evaluate(t).slope == 0.0);
  }
  CurveCursor cursor;
  CHECK(curve.evaluate(5.0, cursor).value == 7.0);
}

TEST_CASE("evaluation is finite for any time, however far outside the curve", "[curve]") {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double huge = std::numeric_limits<double>::max();
  for (Extrapolation e : {Extrapolation::held, Extrapolation::linear}) {
    std::vector<Knot> knots{{0.0, 1.0}, {1.0, 3.0}, {2.0, -4.0}};
    const Curve curve(knots, e, e);
    for (double t : {-inf, -huge, -1e300, -1e6, 1e6, 1e300, huge, inf, nan}) {
      CurveCursor cursor;
      const CurveSample plain = curve.evaluate(t);
      const CurveSample hinted = curve.evaluate(t, cursor);
      CHECK(std::isfinite(plain.value));
      CHECK(std::isfinite(plain.slope));
      CHECK(std::isfinite(hinted.value));
      CHECK(std::isfinite(curve.second_derivative(t)));
    }
  }
}

TEST_CASE("a NaN time reads as the start time", "[curve]") {
  const Curve curve = uneven_curve();
  CHECK(curve.value(std::numeric_limits<double>::quiet_NaN()) == curve.value(curve.start_time()));
}

TEST_CASE("cursor evaluation equals plain evaluation for increasing times", "[curve][cursor]") {
  std::mt19937 random(1234);
  std::uniform_real_distribution<double> gap(0.01, 2.0), value(-10.0, 10.0);
  std::vector<Knot> knots;
  double t = 0.0;
  for (int i = 0; i < 200; ++i) {
    knots.push_back({t, value(random)});
    t += gap(random);
  }
  knots[50].interpolation = Interpolation::step;
  knots[51].interpolation = Interpolation::linear;
  const Curve curve(knots, Extrapolation::linear, Extrapolation::linear);
  CurveCursor cursor;
  for (double x = -3.0; x < curve.end_time() + 3.0; x += 0.003) {
    const CurveSample a = curve.evaluate(x);
    const CurveSample b = curve.evaluate(x, cursor);
    REQUIRE(a.value == b.value);
    REQUIRE(a.slope == b.slope);
  }
}

TEST_CASE("cursor evaluation equals plain evaluation for random times", "[curve][cursor]") {
  std::mt19937 random(99);
  const Curve curve = uneven_curve(SlopeRule::monotone);
  std::uniform_real_distribution<double> time(-2.0, 9.0);
  CurveCursor cursor;
  for (int i = 0; i < 5000; ++i) {
    const double x = i % 97 == 0 ? curve.knots()[static_cast<std::size_t>(i) % 5].time : time(random);
    const CurveSample a = curve.evaluate(x);
    const CurveSample b = curve.evaluate(x, cursor);
    REQUIRE(a.value == b.value);
    REQUIRE(a.slope == b.slope);
  }
  CurveCursor stale{123456};  // a hint from another, longer curve is still safe
  CHECK(curve.evaluate(3.2, stale).value == curve.value(3.2));
}

TEST_CASE("cursor evaluation equals plain evaluation for jumps of any size", "[curve][cursor]") {
  // Increasing times with steps from a tiny fraction of a segment to hundreds of segments, which
  // exercise the current-segment, next-segment and galloping-search paths.
  std::vector<Knot> knots;
  for (int i = 0; i < 2000; ++i) knots.push_back({i * 0.5 + (i % 7) * 0.05, std::sin(i * 0.3)});
  const Curve curve(knots);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> exponent(-4.0, 2.5);
  CurveCursor cursor;
  for (int sweep = 0; sweep < 20; ++sweep) {
    for (double t = curve.start_time() - 1.0; t < curve.end_time() + 1.0; t += std::pow(10.0, exponent(random))) {
      const CurveSample a = curve.evaluate(t);
      const CurveSample b = curve.evaluate(t, cursor);
      REQUIRE(a.value == b.value);
      REQUIRE(a.slope == b.slope);
    }
    CHECK(curve.evaluate(curve.end_time(), cursor).value == curve.knots().back().value);
  }
}

TEST_CASE("the second derivative of a curve built from a cubic is the cubic's", "[curve]") {
  // f(t) = 1 - t + 0.5 t^2 + 0.25 t^3, f' = -1 + t + 0.75 t^2, f'' = 1 + 1.5 t, knots with user slopes.
  const auto f = [](double t) { return 1 - t + 0.5 * t * t + 0.25 * t * t * t; };
  const auto df = [](double t) { return -1 + t + 0.75 * t * t; };
  std::vector<Knot> knots;
  for (double t : {-2.0, -0.5, 1.0, 4.0}) knots.push_back({t, f(t), df(t), df(t), SlopeRule::user});
  const Curve curve(knots);
  for (double t = -2.0; t <= 4.0; t += 0.125) {
    CHECK(curve.value(t) == Approx(f(t)).margin(1e-12));
    CHECK(curve.evaluate(t).slope == Approx(df(t)).margin(1e-12));
    CHECK(curve.second_derivative(t) == Approx(1 + 1.5 * t).margin(1e-11));
  }
}

TEST_CASE("bad knots throw std::invalid_argument naming the knot", "[curve][validation]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const struct {
    std::vector<Knot> knots;
    std::string expected;
  } table[] = {
      {{{0, 0}, {1, nan}}, "knot 1: value nan is not finite"},
      {{{0, 0}, {1, 1}, {inf, 2}}, "knot 2: time inf is not finite"},
      {{{nan, 0}}, "knot 0: time nan is not finite"},
      {{{0, 0}, {1, 1}, {2, 2}, {2, 3}}, "knot 3: time 2 is not after knot 2's time 2"},
      {{{0, 0}, {3, 1}, {1, 2}}, "knot 2: time 1 is not after knot 1's time 3"},
      {{}, "a curve needs at least 1 knot, got 0"},
  };
  for (const auto& row : table) CHECK(message_of_construction(row.knots) == row.expected);

  Knot bad_slope{1.0, 0.0, 0.0, -inf, SlopeRule::user, true};
  CHECK(message_of_construction({{0, 0}, bad_slope}) == "knot 1: out_slope -inf is not finite");
  Knot unbroken{1.0, 0.0, 1.0, 2.0, SlopeRule::user, false};
  CHECK(message_of_construction({{0, 0}, unbroken}) ==
        "knot 1: in_slope 1 differs from out_slope 2 but the knot is not broken");
  CHECK_THROWS_AS(Curve::from_values(std::vector<double>{0, 1}, std::vector<double>{0}), std::invalid_argument);
}

TEST_CASE("rules other than user replace the slopes given with the knots", "[curve]") {
  const Curve curve(std::vector<Knot>{{0, 0, 9, 9}, {1, 1, 9, 9, SlopeRule::flat}});
  CHECK(curve.knots()[0].out_slope == Approx(1.0));  // Catmull-Rom end: secant
  CHECK(curve.knots()[1].in_slope == 0.0);
}

TEST_CASE("segment_at finds the segment owning a time", "[curve]") {
  const Curve curve = uneven_curve();  // times 0, 1, 3, 3.5, 7
  const struct {
    double t;
    std::size_t segment;
  } table[] = {{-1.0, 0}, {0.0, 0}, {0.99, 0}, {1.0, 1}, {3.25, 2}, {3.5, 3}, {7.0, 3}, {8.0, 3}};
  for (const auto& row : table) CHECK(curve.segment_at(row.t) == row.segment);
}

TEST_CASE("curves reject numbers whose slopes could overflow, and stay finite at the limits", "[curve][errors]") {
  using pace::anim::Curve;
  using pace::anim::Knot;
  // Beyond ±1e100, or knots closer than 1e-50: rejected, naming the knot.
  CHECK_THROWS_WITH(Curve({Knot{0, 0}, Knot{1, 1e300}}), Catch::Contains("knot 1: value"));
  CHECK_THROWS_WITH(Curve({Knot{0, 0}, Knot{1e-320, 1}}), Catch::Contains("knot 1: time"));
  CHECK_THROWS_WITH(Curve({Knot{0, 0}, Knot{1e-60, 1}}), Catch::Contains("less than 1e-50"));
  // At the limits every value, slope and second derivative is finite.
  const Curve steep({Knot{0, -1e100}, Knot{1e-50, 1e100}, Knot{1, -1e100}});
  for (const double t : {-1.0, 0.0, 0.5e-50, 1e-50, 0.5, 1.0, 2.0}) {
    INFO("t = " << t);
    const auto sample = steep.evaluate(t);
    CHECK(std::isfinite(sample.value));
    CHECK(std::isfinite(sample.slope));
    CHECK(std::isfinite(steep.second_derivative(t)));
  }
}
