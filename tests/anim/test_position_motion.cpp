// PositionMotion x(u(s(t))): constant speed per frame, eases against their formulas, degenerate
// paths, retiming, editing, copies. Reference lengths by adaptive Simpson on |x'(u)|.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "pace/anim/position_motion.h"

using namespace pace::anim;

namespace {

double simpson(const Path& path, double a, double b, double fa, double fm, double fb, double whole, double tolerance,
               int depth) {
  auto speed = [&path](double u) { return glm::length(path.derivative(u)); };
  const double m = 0.5 * (a + b);
  const double flm = speed(0.5 * (a + m)), frm = speed(0.5 * (m + b));
  const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  if (depth <= 0 || std::abs(left + right - whole) <= 15.0 * tolerance)
    return left + right + (left + right - whole) / 15.0;
  return simpson(path, a, m, fa, flm, fm, left, 0.5 * tolerance, depth - 1) +
         simpson(path, m, b, fm, frm, fb, right, 0.5 * tolerance, depth - 1);
}

// Reference arc length between u = a and u = b (a <= b), segment by segment (the speed may kink at
// segment boundaries), adaptive Simpson to 1e-13 per piece.
double reference_length(const Path& path, double a, double b) {
  double total = 0.0;
  for (std::size_t i = 0; i < path.segment_count(); ++i) {
    const double lo = std::max(a, path.segment_start(i)), hi = std::min(b, path.segment_end(i));
    if (!(hi > lo)) continue;
    auto speed = [&path](double u) { return glm::length(path.derivative(u)); };
    const double fa = speed(lo), fm = speed(0.5 * (lo + hi)), fb = speed(hi);
    total += simpson(path, lo, hi, fa, fm, fb, (hi - lo) / 6.0 * (fa + 4.0 * fm + fb), 1e-13, 50);
  }
  return total;
}

Path uneven_path() {
  return Path::catmull_rom({{0, 0, 0}, {0.02, 0.01, 0}, {3, 1, 0}, {3.3, 1.2, 0.1}, {10, -2, 1}, {10.5, 0, 0}});
}

// Arc length covered between successive frames first..last must all be length / frames.
void check_constant_speed(const PositionMotion& motion, double first, double last, double tolerance) {
  const double step = motion.length() / (last - first);
  double previous_u = motion.u_at_time(first);
  for (double t = first + 1.0; t <= last; t += 1.0) {
    const double u = motion.u_at_time(t);
    REQUIRE(std::isfinite(u));
    CHECK(reference_length(motion.path(), previous_u, u) == Approx(step).margin(tolerance * motion.length()));
    previous_u = u;
  }
}

}  // namespace

TEST_CASE("constant speed covers equal arc length every frame", "[position_motion]") {
  const PositionMotion motion(uneven_path(), DistanceTiming::constant_speed({1.0, 100.0}));
  REQUIRE(motion.length() == Approx(reference_length(motion.path(), 0.0, 5.0)).epsilon(1e-10));
  check_constant_speed(motion, 1.0, 100.0, 1e-6);
  CHECK(motion.s_at_time(50.5) == Approx(motion.length() / 2).epsilon(1e-15));
  CHECK(glm::length(motion.position(1.0) - glm::dvec3(0, 0, 0)) == 0.0);
  CHECK(glm::length(motion.position(100.0) - glm::dvec3(10.5, 0, 0)) <= 1e-12);
  CHECK(glm::length(motion.position(-10.0) - motion.position(1.0)) == 0.0);  // clamped before
}

TEST_CASE("the chords method also gives equal steps, to its own accuracy", "[position_motion]") {
  ArcLengthOptions options;
  options.method = ArcLengthMethod::chords;
  const PositionMotion motion(uneven_path(), DistanceTiming::constant_speed({1.0, 100.0}), options);
  check_constant_speed(motion, 1.0, 100.0, 1.5e-4);
}

TEST_CASE("sine ease moves the reference distance L (1 - cos(pi x)) / 2", "[position_motion]") {
  const PositionMotion motion(uneven_path(), DistanceTiming::sine_ease({0.0, 24.0}));
  const double length = motion.length();
  for (int frame = 0; frame <= 24; ++frame) {
    const double expected = length * (1.0 - std::cos(std::numbers::pi * frame / 24.0)) / 2.0;
    CHECK(motion.s_at_time(frame) == Approx(expected).margin(1e-14 * length));
    CHECK(reference_length(motion.path(), 0.0, motion.u_at_time(frame)) == Approx(expected).margin(1e-7 * length));
  }
}

TEST_CASE("parametric timing is linear in u and reports the distance it reaches", "[position_motion]") {
  const PositionMotion motion(uneven_path(), DistanceTiming::parametric({0.0, 50.0}));
  for (int frame = 0; frame <= 50; frame += 5) {
    const double u = 5.0 * frame / 50.0;
    CHECK(motion.u_at_time(frame) == Approx(u).margin(1e-14));
    CHECK(motion.s_at_time(frame) == Approx(reference_length(motion.path(), 0.0, u)).margin(1e-7 * motion.length()));
  }
}

TEST_CASE("a path of two identical points stays at the point", "[position_motion][degenerate]") {
  const PositionMotion motion(Path::catmull_rom({{1, 2, 3}, {1, 2, 3}}), DistanceTiming::sine_ease({0, 10}));
  CHECK(motion.length() == 0.0);
  for (double t : {-1.0, 0.0, 3.3, 10.0, 20.0, static_cast<double>(NAN)}) {
    CHECK(motion.s_at_time(t) == 0.0);
    CHECK(glm::length(motion.position(t) - glm::dvec3(1, 2, 3)) == 0.0);
  }
}

TEST_CASE("constant speed holds through a cusp and across a held segment", "[position_motion][degenerate]") {
  SECTION("cusp x(u) = (u^2, u^3)") {
    const PositionMotion motion(
        Path::hermite({{1, -1, 0}, {0, 0, 0}, {1, 1, 0}}, {{-2, 3, 0}, {0, 0, 0}, {2, 3, 0}}, {-1, 0, 1}),
        DistanceTiming::constant_speed({0, 40}));
    check_constant_speed(motion, 0.0, 40.0, 1e-6);
  }
  SECTION("held segment") {
    const PositionMotion motion(Path::hermite({{0, 0, 0}, {2, 0, 0}, {2, 0, 0}, {2, 3, 0}},
                                              {{2, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 3, 0}}, {0, 1, 2, 3}),
                                DistanceTiming::constant_speed({0, 50}));
    check_constant_speed(motion, 0.0, 50.0, 1e-6);
  }
  SECTION("collinear, unevenly spaced") {
    const PositionMotion motion(Path::catmull_rom({{0, 0, 0}, {0.1, 0, 0}, {5, 0, 0}, {5.2, 0, 0}}),
                                DistanceTiming::constant_speed({0, 30}));
    check_constant_speed(motion, 0.0, 30.0, 1e-6);
  }
  SECTION("clamped B-spline") {
    const PositionMotion motion(Path::bspline({{0, 0, 0}, {1, 4, 0}, {2, 4, 0}, {8, 0, 1}, {9, 1, 0}}),
                                DistanceTiming::constant_speed({0, 30}));
    check_constant_speed(motion, 0.0, 30.0, 1e-6);
  }
}

TEST_CASE("retiming a path changes when it reaches a point, never which: against its closed-form arc length",
          "[position_motion]") {
  // Two straight Hermite segments meeting at a held corner, so arc length is known in closed form:
  // x = -2u^3 + 6u on the first (tangents 6 and 0, from (0, 0, 0) to (4, 0, 0), 4 units), then
  // z = -3u^3 + 6u^2 on the second (tangents 0 and 3, to (4, 0, 3), 3 units). The point at arc
  // length s is (s, 0, 0) up to s = 4, then (4, 0, s - 4).
  const Path corner = Path::hermite({{0, 0, 0}, {4, 0, 0}, {4, 0, 3}}, {{6, 0, 0}, {0, 0, 0}, {0, 0, 3}});
  const auto at_length = [](double s) { return s <= 4 ? glm::dvec3(s, 0, 0) : glm::dvec3(4, 0, s - 4); };
  const auto at_parameter = [](double u) {
    return u <= 1 ? glm::dvec3(-2 * u * u * u + 6 * u, 0, 0)
                  : glm::dvec3(4, 0, -3 * std::pow(u - 1, 3) + 6 * (u - 1) * (u - 1));
  };
  const PositionMotion even(corner, DistanceTiming::constant_speed({0.0, 60.0}));
  PositionMotion eased = even;
  eased.set_timing(DistanceTiming::sine_ease({0.0, 60.0}));
  PositionMotion naive = even;
  naive.set_timing(DistanceTiming::parametric({0.0, 60.0}));
  REQUIRE(even.length() == Approx(7).epsilon(1e-12));
  const double tolerance = 1e-8 * 7;
  for (int i = 0; i <= 600; ++i) {
    const double t = 0.1 * i, x = t / 60;
    INFO("t = " << t);
    CHECK(glm::length(even.position(t) - at_length(7 * x)) <= tolerance);
    CHECK(glm::length(eased.position(t) - at_length(7 * (1 - std::cos(std::numbers::pi * x)) / 2)) <= tolerance);
    CHECK(glm::length(naive.position(t) - at_parameter(2 * x)) <= 1e-12);
    // The eased motion reaches the even one's point of time t at t' with (1 - cos(pi t' / 60)) / 2 = t / 60.
    const double t_eased = 60 / std::numbers::pi * std::acos(1 - 2 * x);
    CHECK(glm::length(eased.position(t_eased) - even.position(t)) <= tolerance);
  }
}

TEST_CASE("moving a point re-measures and agrees with a fresh motion", "[position_motion]") {
  PositionMotion motion(uneven_path(), DistanceTiming::sine_ease({0.0, 30.0}));
  const PositionMotion before = motion;
  const SegmentRange changed = motion.set_point(3, {4, 4, 0});
  CHECK(changed.contains(3));
  const PositionMotion fresh(motion.path(), DistanceTiming::sine_ease({0.0, 30.0}));
  CHECK(motion.length() == Approx(fresh.length()).epsilon(1e-12));
  CHECK(motion.length() != Approx(before.length()).epsilon(1e-6));
  for (int frame = 0; frame <= 30; ++frame)
    CHECK(glm::length(motion.position(frame) - fresh.position(frame)) <= 1e-8 * motion.length());
  // The copy taken before the edit is unaffected.
  const PositionMotion original(uneven_path(), DistanceTiming::sine_ease({0.0, 30.0}));
  CHECK(glm::length(before.position(12.0) - original.position(12.0)) == 0.0);
}

TEST_CASE("copies and moves evaluate identically", "[position_motion]") {
  const PositionMotion motion(uneven_path(), DistanceTiming::acceleration_ease({0.0, 20.0}, 0.25, 0.75));
  PositionMotion copy = motion;
  const PositionMotion moved = std::move(copy);
  for (double t = -2.0; t <= 22.0; t += 0.7) {
    CHECK(moved.position(t) == motion.position(t));
    CHECK(moved.s_at_time(t) == motion.s_at_time(t));
  }
}

TEST_CASE("Newton polish option refines lookups of a coarse table", "[position_motion]") {
  ArcLengthOptions options;
  options.inverse_relative_tolerance = 1e-6;
  const PositionMotion coarse(uneven_path(), DistanceTiming::constant_speed({1.0, 100.0}), options);
  options.newton_polish = true;
  const PositionMotion polished(uneven_path(), DistanceTiming::constant_speed({1.0, 100.0}), options);
  double worst_coarse = 0.0, worst_polished = 0.0;
  for (int frame = 1; frame <= 100; ++frame) {
    const double s = coarse.s_at_time(frame);
    worst_coarse = std::max(worst_coarse, std::abs(reference_length(coarse.path(), 0.0, coarse.u_at_time(frame)) - s));
    worst_polished =
        std::max(worst_polished, std::abs(reference_length(polished.path(), 0.0, polished.u_at_time(frame)) - s));
  }
  INFO("coarse " << worst_coarse << ", polished " << worst_polished);
  CHECK(worst_polished < 0.01 * worst_coarse);
  CHECK(worst_polished <= 1e-9 * coarse.length());
}
