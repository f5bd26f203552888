// The Hermite basis against closed forms: it must reproduce any cubic exactly when given the
// cubic's values and derivatives at the ends.
#include <catch2/catch.hpp>

#include "pace/anim/hermite.h"

using pace::anim::hermite;
using pace::anim::hermite_unit;

namespace {

struct Cubic {
  double a, b, c, d;  // a + b t + c t^2 + d t^3
  double value(double t) const { return a + t * (b + t * (c + t * d)); }
  double first(double t) const { return b + t * (2 * c + 3 * d * t); }
  double second(double t) const { return 2 * c + 6 * d * t; }
};

}  // namespace

TEST_CASE("hermite reproduces any cubic from its end values and derivatives", "[hermite]") {
  struct Row {
    Cubic cubic;
    double t0, t1;
  };
  const Row rows[] = {
      {{1, 0, 0, 0}, 0, 1},          // constant
      {{-2, 3, 0, 0}, -1, 4},        // line
      {{0, 0, 1, 0}, 0.5, 2.5},      // parabola
      {{1, -2, 0.5, 3}, -2, 3},      // general cubic
      {{0, 0, 0, -1}, 10, 10.25},    // short interval, pure t^3
      {{5, 1, -7, 2}, -100, -97.5},  // far from the origin
  };
  for (const Row& row : rows) {
    const Cubic& f = row.cubic;
    for (int i = 0; i <= 20; ++i) {
      const double t = row.t0 + (row.t1 - row.t0) * i / 20.0;
      const auto h = hermite(t, row.t0, row.t1, f.value(row.t0), f.first(row.t0), f.value(row.t1), f.first(row.t1));
      const double scale = 1.0 + std::abs(f.value(t));
      CHECK(h.value == Approx(f.value(t)).margin(1e-12 * scale));
      CHECK(h.first == Approx(f.first(t)).margin(1e-10 * (1.0 + std::abs(f.first(t)))));
      CHECK(h.second == Approx(f.second(t)).margin(1e-8 * (1.0 + std::abs(f.second(t)))));
    }
  }
}

TEST_CASE("hermite_unit matches the textbook basis functions", "[hermite]") {
  // h00 = 2s^3 - 3s^2 + 1, h10 = s^3 - 2s^2 + s, h01 = -2s^3 + 3s^2, h11 = s^3 - s^2.
  for (double s : {0.0, 0.1, 0.25, 0.5, 0.8, 1.0}) {
    const double h00 = 2 * s * s * s - 3 * s * s + 1;
    const double h10 = s * s * s - 2 * s * s + s;
    const double h01 = -2 * s * s * s + 3 * s * s;
    const double h11 = s * s * s - s * s;
    CHECK(hermite_unit(s, 1, 0, 0, 0).value == Approx(h00).margin(1e-15));
    CHECK(hermite_unit(s, 0, 1, 0, 0).value == Approx(h10).margin(1e-15));
    CHECK(hermite_unit(s, 0, 0, 1, 0).value == Approx(h01).margin(1e-15));
    CHECK(hermite_unit(s, 0, 0, 0, 1).value == Approx(h11).margin(1e-15));
  }
}

TEST_CASE("hermite meets its end conditions exactly at the ends", "[hermite]") {
  const auto start = hermite_unit(0.0, 2.0, -1.0, 5.0, 3.0);
  CHECK(start.value == 2.0);
  CHECK(start.first == -1.0);
  const auto end = hermite_unit(1.0, 2.0, -1.0, 5.0, 3.0);
  CHECK(end.value == Approx(5.0).margin(1e-15));
  CHECK(end.first == Approx(3.0).margin(1e-15));
}

TEST_CASE("hermite is usable in constant expressions", "[hermite]") {
  constexpr auto mid = hermite_unit(0.5, 0.0, 0.0, 1.0, 0.0);
  STATIC_REQUIRE(mid.value == 0.5);
}

TEST_CASE("hermite_basis weights reproduce a cubic from its end values and slopes", "[hermite]") {
  // p(s) = 1 - 2 s + 0.5 s^2 + 3 s^3: p(0) = 1, p'(0) = -2, p(1) = 2.5, p'(1) = -2 + 1 + 9 = 8.
  const Cubic f{1, -2, 0.5, 3};
  for (int i = 0; i <= 8; ++i) {
    const double s = i / 8.0;  // eighths: every product below is exact in double
    const pace::anim::HermiteBasis w = pace::anim::hermite_basis(s);
    CHECK(w.h00 * 1 + w.h10 * -2 + w.h01 * 2.5 + w.h11 * 8 == f.value(s));
    CHECK(w.d00 * 1 + w.d10 * -2 + w.d01 * 2.5 + w.d11 * 8 == f.first(s));
  }
  // The weights themselves at the midpoint, by hand: h00 = h01 = 1/2, h10 = -h11 = 1/8.
  const pace::anim::HermiteBasis mid = pace::anim::hermite_basis(0.5);
  CHECK(mid.h00 == 0.5);
  CHECK(mid.h10 == 0.125);
  CHECK(mid.h01 == 0.5);
  CHECK(mid.h11 == -0.125);
  CHECK(mid.d00 == -1.5);
  CHECK(mid.d10 == -0.25);
  CHECK(mid.d01 == 1.5);
  CHECK(mid.d11 == -0.25);
}
