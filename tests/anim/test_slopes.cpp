// Slope rules against hand-computed values, and the monotone rule's no-overshoot guarantee.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <vector>

#include "pace/anim/curve.h"
#include "pace/anim/slopes.h"

using namespace pace::anim;

namespace {

// times 0, 1, 3, 3.5, 7 (uneven); values 0, 2, -1, 4, 4.5.
// Secants d0 = 2, d1 = -1.5, d2 = 10, d3 = 1/7.
Curve uneven(SlopeRule rule) {
  return Curve::from_values(std::vector<double>{0.0, 1.0, 3.0, 3.5, 7.0}, std::vector<double>{0.0, 2.0, -1.0, 4.0, 4.5},
                            rule);
}

}  // namespace

TEST_CASE("Catmull-Rom slopes on uneven knots match hand-computed values", "[slopes]") {
  const Curve curve = uneven(SlopeRule::catmull_rom);
  // m_i = (v_{i+1} - v_{i-1}) / (t_{i+1} - t_{i-1}); one-sided secants at the ends.
  const double expected[] = {2.0 / 1.0, (-1.0 - 0.0) / (3.0 - 0.0), (4.0 - 2.0) / (3.5 - 1.0),
                             (4.5 + 1.0) / (7.0 - 3.0), (4.5 - 4.0) / (7.0 - 3.5)};
  for (std::size_t i = 0; i < curve.size(); ++i) {
    INFO("knot " << i);
    CHECK(curve.knots()[i].in_slope == Approx(expected[i]));
    CHECK(curve.knots()[i].out_slope == Approx(expected[i]));
    CHECK_FALSE(curve.knots()[i].broken);
  }
}

TEST_CASE("flat slopes are zero", "[slopes]") {
  const Curve curve = uneven(SlopeRule::flat);
  for (const Knot& k : curve.knots()) {
    CHECK(k.in_slope == 0.0);
    CHECK(k.out_slope == 0.0);
  }
  // A flat knot is a stationary point of the curve.
  CHECK(curve.evaluate(3.0).slope == 0.0);
}

TEST_CASE("linear slopes point at the neighbours and break the knot", "[slopes]") {
  const Curve curve = uneven(SlopeRule::linear);
  const struct {
    double in, out;
  } expected[] = {{2.0, 2.0}, {2.0, -1.5}, {-1.5, 10.0}, {10.0, 1.0 / 7.0}, {1.0 / 7.0, 1.0 / 7.0}};
  for (std::size_t i = 0; i < curve.size(); ++i) {
    INFO("knot " << i);
    CHECK(curve.knots()[i].in_slope == Approx(expected[i].in));
    CHECK(curve.knots()[i].out_slope == Approx(expected[i].out));
    CHECK(curve.knots()[i].broken);
  }
  // Hermite segments whose end slopes both equal the secant are straight lines.
  CHECK(curve.value(2.0) == Approx(0.5));
  CHECK(curve.value(3.25) == Approx(1.5));
}

TEST_CASE("monotone slopes match the Fritsch-Butland harmonic mean by hand", "[slopes]") {
  const Curve curve = uneven(SlopeRule::monotone);
  // Knots 1 and 2 are extrema (secants change sign): flat. Knot 3: h- = 0.5, h+ = 3.5,
  // w- = 2 h+ + h- = 7.5, w+ = h+ + 2 h- = 4.5, m = 12 / (7.5 / 10 + 4.5 / (1/7)) = 12 / 32.25.
  const double expected[] = {2.0, 0.0, 0.0, 12.0 / 32.25, 1.0 / 7.0};
  for (std::size_t i = 0; i < curve.size(); ++i) {
    INFO("knot " << i);
    CHECK(curve.knots()[i].out_slope == Approx(expected[i]).margin(1e-15));
  }
}

TEST_CASE("monotone slopes on equal secants reproduce the line", "[slopes]") {
  const Curve curve =
      Curve::from_values(std::vector<double>{0, 1, 3, 6}, std::vector<double>{0, 2, 6, 12}, SlopeRule::monotone);
  for (const Knot& k : curve.knots()) CHECK(k.out_slope == Approx(2.0));
}

TEST_CASE("a monotone curve never overshoots on random monotone data", "[slopes][monotone]") {
  std::mt19937 random(20261213);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + trial % 30;
    const double direction = trial % 2 == 0 ? 1.0 : -1.0;
    std::vector<double> times{0.0}, values{0.0};
    for (int i = 1; i < n; ++i) {
      // Gaps over four orders of magnitude; some flat steps; some huge jumps.
      const double gap = std::pow(10.0, 4.0 * unit(random) - 2.0);
      const double r = unit(random);
      const double rise = r < 0.15 ? 0.0 : r > 0.9 ? 1000.0 * unit(random) : unit(random);
      times.push_back(times.back() + gap);
      values.push_back(values.back() + direction * rise);
    }
    const Curve curve = Curve::from_values(times, values, SlopeRule::monotone);
    for (std::size_t s = 0; s + 1 < times.size(); ++s) {
      const double lo = std::min(values[s], values[s + 1]);
      const double hi = std::max(values[s], values[s + 1]);
      const double tolerance = 1e-12 * (1.0 + std::abs(hi));
      double previous = values[s];
      for (int j = 0; j <= 64; ++j) {
        const double t = times[s] + (times[s + 1] - times[s]) * j / 64.0;
        const double v = curve.value(t);
        INFO("trial " << trial << " segment " << s << " sample " << j);
        REQUIRE(v >= lo - tolerance);
        REQUIRE(v <= hi + tolerance);
        REQUIRE(direction * (v - previous) >= -tolerance);  // monotone within the segment
        previous = v;
      }
    }
  }
}

TEST_CASE("a monotone curve stays within each segment's values on any data", "[slopes][monotone]") {
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 3.0);
  std::vector<double> times, values;
  for (int i = 0; i < 300; ++i) {
    times.push_back(0.5 * i + 0.2 * (i % 3));
    values.push_back(noise(random));
  }
  const Curve curve = Curve::from_values(times, values, SlopeRule::monotone);
  for (std::size_t s = 0; s + 1 < times.size(); ++s) {
    const double lo = std::min(values[s], values[s + 1]) - 1e-12;
    const double hi = std::max(values[s], values[s + 1]) + 1e-12;
    for (int j = 0; j <= 32; ++j) {
      const double v = curve.value(times[s] + (times[s + 1] - times[s]) * j / 32.0);
      REQUIRE(v >= lo);
      REQUIRE(v <= hi);
    }
  }
}

TEST_CASE("Catmull-Rom, unlike monotone, does overshoot a step", "[slopes][monotone]") {
  // Guards the monotone test against passing trivially: the same data overshoots with Catmull-Rom.
  const std::vector<double> times{0, 1, 2, 3}, values{0, 0, 1, 1};
  const Curve cr = Curve::from_values(times, values, SlopeRule::catmull_rom);
  const Curve mono = Curve::from_values(times, values, SlopeRule::monotone);
  // Catmull-Rom slope at knot 1 is 0.5, so segment 0 (0 -> 0, slopes 0 and 0.5) dips below 0.
  CHECK(cr.value(0.75) < -1e-3);
  CHECK(mono.value(0.75) == 0.0);
}

TEST_CASE("slope rule functions read only the immediate neighbours", "[slopes]") {
  std::vector<Knot> knots{{0, 0}, {1, 1}, {2, 4}, {3, 9}, {4, 16}};
  const double before = catmull_rom_slope(knots, 2);
  knots[0].value = 100.0;  // two knots away
  knots[4].value = -100.0;
  CHECK(catmull_rom_slope(knots, 2) == before);
  CHECK(before == Approx(4.0));  // (9 - 1) / (3 - 1), the derivative of t^2 at 2
}
