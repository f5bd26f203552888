// Arc-length table: Gauss–Legendre rules, closed-form lengths, inverse accuracy against an
// independent reference (adaptive Simpson + bisection), degenerate curves, edit re-measurement.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "pace/anim/arc_length.h"
#include "pace/anim/gauss_legendre.h"
#include "pace/anim/path.h"
#include "pace/anim/path_arc_length.h"

using namespace pace::anim;

namespace {

// Independent reference: adaptive Simpson on the speed, tolerance 1e-14 absolute.
double simpson_piece(const std::function<double(double)>& f, double a, double b, double fa, double fm, double fb,
                     double whole, double tolerance, int depth) {
  const double m = 0.5 * (a + b);
  const double lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  if (depth <= 0 || std::abs(left + right - whole) <= 15.0 * tolerance)
    return left + right + (left + right - whole) / 15.0;
  return simpson_piece(f, a, m, fa, flm, fm, left, 0.5 * tolerance, depth - 1) +
         simpson_piece(f, m, b, fm, frm, fb, right, 0.5 * tolerance, depth - 1);
}

double reference_length(const std::function<double(double)>& speed, double a, double b) {
  if (!(b > a)) return 0.0;
  const double fa = speed(a), fm = speed(0.5 * (a + b)), fb = speed(b);
  return simpson_piece(speed, a, b, fa, fm, fb, (b - a) / 6.0 * (fa + 4.0 * fm + fb), 1e-14, 50);
}

// The planar cubic x(u) = (u − u³/3, u²): x'(u) = (1 − u², 2u), |x'(u)| = 1 + u², s(u) = u + u³/3.
glm::dvec3 square_speed_position(double u) { return {u - u * u * u / 3.0, u * u, 0.0}; }
glm::dvec3 square_speed_derivative(double u) { return {1.0 - u * u, 2.0 * u, 0.0}; }
double square_speed_length(double u) { return u + u * u * u / 3.0; }

MeasuredCurve square_speed_curve() { return {square_speed_position, square_speed_derivative}; }

// A uniform Catmull-Rom curve written out here (independent of Path): u = 0..5 over 6 points with
// very uneven spacing; end tangents are the one-sided differences.
struct UnevenCatmullRom {
  std::vector<glm::dvec3> points{{0, 0, 0},        {0.01, 0.002, 0}, {0.03, 0.0, 0.01},
                                 {4.0, 1.0, -0.5}, {4.2, 1.3, -0.4}, {40.0, -3.0, 2.0}};
  [[nodiscard]] glm::dvec3 tangent(std::size_t i) const {
    const std::size_t last = points.size() - 1;
    if (i == 0) return points[1] - points[0];
    if (i == last) return points[last] - points[last - 1];
    return 0.5 * (points[i + 1] - points[i - 1]);
  }
  [[nodiscard]] std::size_t segment(double u) const {
    return static_cast<std::size_t>(std::clamp(std::floor(u), 0.0, static_cast<double>(points.size() - 2)));
  }
  [[nodiscard]] glm::dvec3 position(double u) const {
    const std::size_t i = segment(u);
    const double x = u - static_cast<double>(i);
    const double h00 = 2 * x * x * x - 3 * x * x + 1, h10 = x * x * x - 2 * x * x + x;
    const double h01 = -2 * x * x * x + 3 * x * x, h11 = x * x * x - x * x;
    return h00 * points[i] + h10 * tangent(i) + h01 * points[i + 1] + h11 * tangent(i + 1);
  }
  [[nodiscard]] glm::dvec3 derivative(double u) const {
    const std::size_t i = segment(u);
    const double x = u - static_cast<double>(i);
    const double d00 = 6 * x * x - 6 * x, d10 = 3 * x * x - 4 * x + 1;
    const double d01 = -6 * x * x + 6 * x, d11 = 3 * x * x - 2 * x;
    return d00 * points[i] + d10 * tangent(i) + d01 * points[i + 1] + d11 * tangent(i + 1);
  }
  [[nodiscard]] MeasuredCurve functions() const {
    return {[this](double u) { return position(u); }, [this](double u) { return derivative(u); }};
  }
  [[nodiscard]] double speed(double u) const { return glm::length(derivative(u)); }
};

// Independent reference for the Catmull-Rom curve: cumulative lengths at 256 equal-u pieces per
// segment by adaptive Simpson, then s(u) = cumulative + Simpson over the last partial piece, and
// u(s) by bisection on that to 1e-13 in u.
class ReferenceArcLength {
 public:
  explicit ReferenceArcLength(const UnevenCatmullRom& curve) : curve_(curve) {
    const double pieces = static_cast<double>(curve.points.size() - 1) * pieces_per_unit;
    cumulative_.push_back(0.0);
    for (int j = 0; j < static_cast<int>(pieces); ++j)
      cumulative_.push_back(cumulative_.back() + length_between(j / pieces_per_unit, (j + 1) / pieces_per_unit));
  }
  [[nodiscard]] double total() const { return cumulative_.back(); }
  [[nodiscard]] double length_at(double u) const {
    const auto j = static_cast<std::size_t>(
        std::clamp(std::floor(u * pieces_per_unit), 0.0, static_cast<double>(cumulative_.size() - 2)));
    return cumulative_[j] + length_between(static_cast<double>(j) / pieces_per_unit, u);
  }
  [[nodiscard]] double parameter_at(double s) const {
    double low = 0.0, high = static_cast<double>(curve_.points.size() - 1);
    while (high - low > 1e-13) {
      const double middle = 0.5 * (low + high);
      (length_at(middle) < s ? low : high) = middle;
    }
    return 0.5 * (low + high);
  }

 private:
  [[nodiscard]] double length_between(double a, double b) const {
    return reference_length([this](double v) { return curve_.speed(v); }, a, b);
  }
  static constexpr double pieces_per_unit = 256.0;
  const UnevenCatmullRom& curve_;
  std::vector<double> cumulative_;
};

struct InverseErrors {
  double worst_s = 0.0;         // max |s_ref(u(s)) − s|
  double worst_position = 0.0;  // max |x(u(s)) − x(u_ref(s))|
};

InverseErrors measure_inverse_errors(const UnevenCatmullRom& curve, const ReferenceArcLength& reference,
                                     const ArcLengthTable& table, int samples) {
  InverseErrors errors;
  for (int i = 0; i < samples; ++i) {
    const double s = reference.total() * (i + 0.5) / samples;
    const double u = table.parameter_at_length(s);
    errors.worst_s = std::max(errors.worst_s, std::abs(reference.length_at(u) - s));
    errors.worst_position =
        std::max(errors.worst_position, glm::length(curve.position(u) - curve.position(reference.parameter_at(s))));
  }
  return errors;
}

}  // namespace

TEST_CASE("Gauss-Legendre rules integrate polynomials up to degree 2N-1 exactly", "[arc_length][quadrature]") {
  // ∫_{-1}^{2} x^k dx = (2^{k+1} − (−1)^{k+1}) / (k + 1)
  auto exact = [](int k) { return (std::pow(2.0, k + 1) - std::pow(-1.0, k + 1)) / (k + 1); };
  for (int k = 0; k <= 5; ++k)
    CHECK(integrate_gauss_legendre<3>([k](double x) { return std::pow(x, k); }, -1.0, 2.0) ==
          Approx(exact(k)).epsilon(1e-14));
  for (int k = 0; k <= 9; ++k)
    CHECK(integrate_gauss_legendre<5>([k](double x) { return std::pow(x, k); }, -1.0, 2.0) ==
          Approx(exact(k)).epsilon(1e-14));
  for (int k = 0; k <= 13; ++k)
    CHECK(integrate_gauss_legendre<7>([k](double x) { return std::pow(x, k); }, -1.0, 2.0) ==
          Approx(exact(k)).epsilon(1e-14));
  // Degree 2N is not exact: the rule really has N points.
  CHECK(integrate_gauss_legendre<5>([](double x) { return std::pow(x, 10); }, -1.0, 2.0) !=
        Approx(exact(10)).epsilon(1e-10));
}

TEST_CASE("adaptive Gauss-Legendre meets its tolerance on a peaked integrand", "[arc_length][quadrature]") {
  // ∫_0^1 1 / (1e-4 + x²) dx = atan(1 / 1e-2) / 1e-2
  const double exact = std::atan(100.0) * 100.0;
  const QuadratureResult result = integrate_adaptive<5>([](double x) { return 1.0 / (1e-4 + x * x); }, 0.0, 1.0, 1e-10);
  CHECK(result.converged);
  CHECK(std::abs(result.value - exact) <= 1e-10);
  CHECK(result.evaluations > 5);
  CHECK(integrate_adaptive<5>([](double) { return 1.0; }, 1.0, 1.0, 1e-10).value == 0.0);
}

TEST_CASE("arc-length method names parse and round-trip", "[arc_length]") {
  CHECK(arc_length_method_from_name("chords") == ArcLengthMethod::chords);
  CHECK(arc_length_method_from_name("adaptive") == ArcLengthMethod::adaptive);
  CHECK(arc_length_method_name(ArcLengthMethod::chords) == "chords");
  CHECK(arc_length_method_name(ArcLengthMethod::adaptive) == "adaptive");
  CHECK_THROWS_AS(arc_length_method_from_name("simpson"), std::invalid_argument);
}

TEST_CASE("arc-length table validates its boundaries and options", "[arc_length]") {
  const MeasuredCurve curve = square_speed_curve();
  CHECK_THROWS_AS(ArcLengthTable(curve, {0.0}), std::invalid_argument);
  CHECK_THROWS_WITH(ArcLengthTable(curve, {0.0, 1.0, 1.0}), Catch::Contains("boundary 2"));
  CHECK_THROWS_WITH(ArcLengthTable(curve, {0.0, NAN}), Catch::Contains("boundary 1"));
  ArcLengthOptions bad;
  bad.chords_per_segment = 0;
  CHECK_THROWS_WITH(ArcLengthTable(curve, {0.0, 1.0}, bad), Catch::Contains("chords_per_segment"));
  bad = {};
  bad.relative_tolerance = 0.0;
  CHECK_THROWS_WITH(ArcLengthTable(curve, {0.0, 1.0}, bad), Catch::Contains("relative_tolerance"));
  CHECK_THROWS_AS(ArcLengthTable(MeasuredCurve{square_speed_position, {}}, {0.0, 1.0}), std::invalid_argument);
  ArcLengthTable table(curve, {0.0, 1.0});
  CHECK_THROWS_AS(table.remeasure(curve, 0, 1), std::invalid_argument);
}

TEST_CASE("an empty table has length 0 and maps every s to u = 0", "[arc_length]") {
  const ArcLengthTable table;
  CHECK(table.length() == 0.0);
  CHECK(table.segment_count() == 0);
  CHECK(table.parameter_at_length(3.0) == 0.0);
  CHECK(table.length_at_parameter(3.0) == 0.0);
  CHECK(table.bytes_per_segment() == 0.0);
}

TEST_CASE("adaptive table matches the closed form s(u) = u + u^3/3 of a square-speed cubic", "[arc_length]") {
  const std::vector<double> boundaries{-1.5, -0.2, 0.7, 2.0};
  const ArcLengthTable table(square_speed_curve(), boundaries);
  const double total = square_speed_length(2.0) - square_speed_length(-1.5);
  CHECK(table.length() == Approx(total).epsilon(1e-12));
  for (std::size_t i = 0; i + 1 < boundaries.size(); ++i) {
    CHECK(table.segment_length(i) ==
          Approx(square_speed_length(boundaries[i + 1]) - square_speed_length(boundaries[i])).epsilon(1e-12));
    CHECK(table.length_at_segment_start(i) ==
          Approx(square_speed_length(boundaries[i]) - square_speed_length(-1.5)).margin(1e-12 * total));
  }
  // u(s) against the exact inverse: the error in s of s(u(s)) is what the tolerance bounds.
  double worst = 0.0;
  for (int i = 0; i <= 2000; ++i) {
    const double s = total * i / 2000.0;
    const double u = table.parameter_at_length(s);
    worst = std::max(worst, std::abs(square_speed_length(u) - square_speed_length(-1.5) - s));
  }
  CHECK(worst <= 1e-9 * total);
  // s(u) of the table inverts u(s).
  for (int i = 0; i <= 100; ++i) {
    const double u = -1.5 + 3.5 * i / 100.0;
    CHECK(table.length_at_parameter(u) ==
          Approx(square_speed_length(u) - square_speed_length(-1.5)).margin(1e-9 * total));
  }
  CHECK(table.parameter_at_length(-1.0) == -1.5);
  CHECK(table.parameter_at_length(total * 2.0) == 2.0);
  CHECK(table.parameter_at_length(NAN) == -1.5);
}

TEST_CASE("chords table undershoots the square-speed cubic by about the chord error", "[arc_length]") {
  ArcLengthOptions options;
  options.method = ArcLengthMethod::chords;
  const ArcLengthTable table(square_speed_curve(), {0.0, 1.0, 2.0}, options);
  const double total = square_speed_length(2.0);
  CHECK(table.node_count() == 101);
  CHECK(table.curve_evaluations() == 102);
  CHECK(table.length() < total);
  CHECK(table.length() > total * (1.0 - 1e-4));
}

TEST_CASE("a straight line with uneven parameter speed has its exact length", "[arc_length]") {
  // x(u) = (3, 4, 0)·u³ on [0, 2]: length 5·8 = 40, speed 15u² (zero at u = 0), s(u) = 5u³.
  const MeasuredCurve line{[](double u) { return glm::dvec3(3.0, 4.0, 0.0) * (u * u * u); },
                           [](double u) { return glm::dvec3(3.0, 4.0, 0.0) * (3.0 * u * u); }};
  // The worst |s(u(s)) - s| / L over 4001 lengths.
  const auto worst_inverse_error = [&](const ArcLengthTable& table) {
    double worst = 0.0;
    for (int i = 0; i <= 4000; ++i) {
      const double s = 40.0 * i / 4000.0;
      const double u = table.parameter_at_length(s);
      REQUIRE(std::isfinite(u));
      worst = std::max(worst, std::abs(5.0 * u * u * u - s) / 40.0);
    }
    return worst;
  };
  // Adaptive: within the requested inverse tolerance 1e-9 (the estimate holds within 1.3x; measured 1.0e-9).
  const ArcLengthTable adaptive(line, {0.0, 0.5, 2.0});
  CHECK(adaptive.length() == Approx(40.0).epsilon(1e-12));
  CHECK(worst_inverse_error(adaptive) <= 1.3e-9);
  // Chords on a straight line measure the length exactly; only the Catmull-Rom inverse errs, and
  // worst next to the end of the longest segment, where it is of second order in the chord length:
  // twice the chords, a quarter of the error (measured 9.9e-5·L at 50 chords, 2.5e-5·L at 100).
  ArcLengthOptions chords;
  chords.method = ArcLengthMethod::chords;
  const ArcLengthTable fifty(line, {0.0, 0.5, 2.0}, chords);
  chords.chords_per_segment = 100;
  const ArcLengthTable hundred(line, {0.0, 0.5, 2.0}, chords);
  CHECK(fifty.length() == Approx(40.0).epsilon(1e-12));
  CHECK(hundred.length() == Approx(40.0).epsilon(1e-12));
  const double error_50 = worst_inverse_error(fifty), error_100 = worst_inverse_error(hundred);
  INFO("worst inverse error / L: " << error_50 << " at 50 chords, " << error_100 << " at 100");
  CHECK(error_50 <= 1.2e-4);
  CHECK(error_50 / error_100 == Approx(4).epsilon(0.1));
}

TEST_CASE("adaptive inverse on an unevenly spaced Catmull-Rom is within 1e-7 of the length", "[arc_length]") {
  const UnevenCatmullRom curve;
  const ReferenceArcLength reference(curve);
  const ArcLengthTable table(curve.functions(), {0, 1, 2, 3, 4, 5});
  const double total = reference.total();
  REQUIRE(table.length() == Approx(total).epsilon(1e-9));
  const InverseErrors errors = measure_inverse_errors(curve, reference, table, 10000);
  INFO("worst |s(u(s)) - s| / L = " << errors.worst_s / total
                                    << ", worst position error / L = " << errors.worst_position / total << ", nodes "
                                    << table.node_count() << ", evaluations " << table.curve_evaluations()
                                    << ", bytes/segment " << table.bytes_per_segment());
  CHECK(errors.worst_s <= 1e-7 * total);
  CHECK(errors.worst_position <= 1e-7 * total);
}

TEST_CASE("chords inverse at 50 chords per segment is within 1.5e-4 of the length", "[arc_length]") {
  const UnevenCatmullRom curve;
  const ReferenceArcLength reference(curve);
  ArcLengthOptions options;
  options.method = ArcLengthMethod::chords;
  const ArcLengthTable table(curve.functions(), {0, 1, 2, 3, 4, 5}, options);
  const double total = reference.total();
  const InverseErrors errors = measure_inverse_errors(curve, reference, table, 10000);
  INFO("worst |s(u(s)) - s| / L = " << errors.worst_s / total
                                    << ", worst position error / L = " << errors.worst_position / total
                                    << ", length error / L = " << (table.length() - total) / total);
  // Measured 7.2e-5·L on this curve (the chords undershoot the 36-unit last segment the most);
  // the bound leaves 2x headroom. Chords always undershoot.
  CHECK(errors.worst_s <= 1.5e-4 * total);
  CHECK(errors.worst_position <= 1.5e-4 * total);
  CHECK(table.length() < total);
}

// ---- bound to Path ----

TEST_CASE("editing one point re-measures only the segments it changed", "[arc_length][path]") {
  Path path =
      Path::catmull_rom({{0, 0, 0}, {1, 2, 0}, {3, 2, 1}, {4, 0, 1}, {6, -1, 0}, {7, 1, 2}, {9, 1, 1}, {10, 3, 0}});
  ArcLengthTable table = measure_arc_length(path);
  const std::size_t full_build = table.curve_evaluations();
  const std::vector<ArcLengthTable::Node> nodes_before(table.nodes().begin(), table.nodes().end());

  const SegmentRange changed = path.set_point(4, {6, -3, 0.5});
  REQUIRE(!changed.empty());
  REQUIRE(changed.last - changed.first + 1 < path.segment_count());

  // Count, and record where, the curve is evaluated during the re-measure.
  std::size_t counted = 0;
  double lowest_u = 1e300, highest_u = -1e300;
  auto record = [&](double u) {
    ++counted;
    lowest_u = std::min(lowest_u, u);
    highest_u = std::max(highest_u, u);
  };
  const MeasuredCurve counting{[&](double u) {
                                 record(u);
                                 return path.position(u);
                               },
                               [&](double u) {
                                 record(u);
                                 return path.derivative(u);
                               }};
  table.remeasure(counting, changed.first, changed.last);

  CHECK(table.curve_evaluations() - full_build == counted);
  CHECK(counted > 0);
  CHECK(counted < full_build);
  CHECK(lowest_u >= path.segment_start(changed.first));
  CHECK(highest_u <= path.segment_end(changed.last));
  // Nodes of the segments before the edit are untouched.
  for (std::size_t k = 0; k < nodes_before.size() && nodes_before[k].parameter < path.segment_start(changed.first);
       ++k) {
    CHECK(table.nodes()[k].parameter == nodes_before[k].parameter);
    CHECK(table.nodes()[k].length == nodes_before[k].length);
    CHECK(table.nodes()[k].start_slope == nodes_before[k].start_slope);
  }
  // The patched table agrees with a fresh measurement of the edited path.
  const ArcLengthTable fresh = measure_arc_length(path);
  CHECK(table.length() == Approx(fresh.length()).epsilon(1e-12));
  for (int i = 0; i <= 500; ++i) {
    const double s = fresh.length() * i / 500.0;
    CHECK(table.parameter_at_length(s) == Approx(fresh.parameter_at_length(s)).margin(1e-8));
  }
  for (std::size_t i = 0; i < path.segment_count(); ++i)
    CHECK(table.segment_length(i) == Approx(fresh.segment_length(i)).epsilon(1e-12));
}

TEST_CASE("an empty segment range re-measures nothing", "[arc_length][path]") {
  const Path path = Path::catmull_rom({{0, 0, 0}, {1, 0, 0}, {2, 1, 0}});
  ArcLengthTable table = measure_arc_length(path);
  const std::size_t before = table.curve_evaluations();
  remeasure_arc_length(table, path, SegmentRange::none());
  CHECK(table.curve_evaluations() == before);
}

TEST_CASE("a path of two identical points has length 0 and finite lookups", "[arc_length][path][degenerate]") {
  const Path path = Path::catmull_rom({{1, 2, 3}, {1, 2, 3}});
  for (ArcLengthMethod method : {ArcLengthMethod::adaptive, ArcLengthMethod::chords}) {
    ArcLengthOptions options;
    options.method = method;
    const ArcLengthTable table = measure_arc_length(path, options);
    CHECK(table.length() == 0.0);
    for (double s : {-1.0, 0.0, 0.5, 1.0}) {
      const double u = table.parameter_at_length(s);
      CHECK(std::isfinite(u));
      CHECK(u >= path.u_begin());
      CHECK(u <= path.u_end());
    }
    CHECK(table.length_at_parameter(0.5) == 0.0);
  }
}

TEST_CASE("a cusp x(u) = (u^2, u^3) has its closed-form length and a monotone finite inverse",
          "[arc_length][path][degenerate]") {
  // Hermite data of (u², u³) at u = −1, 0, 1: the cubic Hermite reproduces it exactly.
  const Path path = Path::hermite({{1, -1, 0}, {0, 0, 0}, {1, 1, 0}}, {{-2, 3, 0}, {0, 0, 0}, {2, 3, 0}}, {-1, 0, 1});
  // |x'| = |u| sqrt(4 + 9u²); ∫_0^1 = ((13)^{3/2} − 8) / 27 per branch.
  const double branch = (std::pow(13.0, 1.5) - 8.0) / 27.0;
  auto exact_length_at = [branch](double u) {
    const double partial = (std::pow(4.0 + 9.0 * u * u, 1.5) - 8.0) / 27.0;
    return u < 0.0 ? branch - partial : branch + partial;
  };
  for (ArcLengthMethod method : {ArcLengthMethod::adaptive, ArcLengthMethod::chords}) {
    ArcLengthOptions options;
    options.method = method;
    const ArcLengthTable table = measure_arc_length(path, options);
    CHECK(table.length() == Approx(2.0 * branch).epsilon(method == ArcLengthMethod::adaptive ? 1e-12 : 1e-4));
    double previous = -2.0, worst = 0.0;
    for (int i = 0; i <= 4000; ++i) {
      const double s = table.length() * i / 4000.0;
      const double u = table.parameter_at_length(s);
      REQUIRE(std::isfinite(u));
      if (method == ArcLengthMethod::adaptive) CHECK(u >= previous);  // monotone by construction
      previous = u;
      worst = std::max(worst, std::abs(exact_length_at(u) - s));
    }
    CHECK(worst <= (method == ArcLengthMethod::adaptive ? 1e-8 : 1e-4) * table.length());
    for (const ArcLengthTable::Node& node : table.nodes()) {
      CHECK(std::isfinite(node.start_slope));
      CHECK(std::isfinite(node.end_slope));
      CHECK(node.start_slope >= 0.0);
    }
  }
}

TEST_CASE("a held segment (equal points, zero tangents) measures 0 and is skipped by u(s)",
          "[arc_length][path][degenerate]") {
  const Path path = Path::hermite({{0, 0, 0}, {2, 0, 0}, {2, 0, 0}, {2, 3, 0}},
                                  {{2, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 3, 0}}, {0, 1, 2, 3});
  const ArcLengthTable table = measure_arc_length(path);
  CHECK(table.segment_length(1) == 0.0);
  CHECK(table.length() == Approx(5.0).epsilon(1e-12));
  // Distance 2 + δ lies on the last segment, past the held one.
  CHECK(table.parameter_at_length(2.0 + 1e-9) >= 2.0);
  CHECK(table.parameter_at_length(2.0 - 1e-9) <= 1.0);
  double previous = -1.0;
  for (int i = 0; i <= 1000; ++i) {
    const double u = table.parameter_at_length(5.0 * i / 1000.0);
    REQUIRE(std::isfinite(u));
    CHECK(u >= previous);
    previous = u;
    // x-coordinate then y-coordinate: the path is two straight legs of lengths 2 and 3.
    const glm::dvec3 x = path.position(u);
    CHECK(x.x + x.y == Approx(5.0 * i / 1000.0).margin(1e-8));
  }
}

TEST_CASE("collinear points: finite results and the length at least the span", "[arc_length][path][degenerate]") {
  // Uneven spacing along a line: the uniform Catmull-Rom may slow down, but stays on the line.
  const Path path = Path::catmull_rom({{0, 0, 0}, {0.1, 0, 0}, {5, 0, 0}, {5.2, 0, 0}});
  const ArcLengthTable table = measure_arc_length(path);
  CHECK(table.length() >= 5.2 - 1e-12);
  for (int i = 0; i <= 1000; ++i) {
    const double u = table.parameter_at_length(table.length() * i / 1000.0);
    REQUIRE(std::isfinite(u));
    CHECK(path.position(u).y == 0.0);
  }
}

TEST_CASE("Newton polish turns a coarse adaptive lookup into an accurate one", "[arc_length][path]") {
  const Path path = Path::catmull_rom({{0, 0, 0}, {0.05, 0.01, 0}, {3, 1, 0}, {3.5, 4, 1}, {12, 0, 0}});
  // Exact node lengths, few nodes: the Hermite inverse between them is only good to ~1e-6·L.
  ArcLengthOptions coarse_options;
  coarse_options.inverse_relative_tolerance = 1e-6;
  const ArcLengthTable coarse = measure_arc_length(path, coarse_options);
  ArcLengthOptions reference_options;
  reference_options.relative_tolerance = 1e-13;
  reference_options.inverse_relative_tolerance = 1e-13;
  const ArcLengthTable accurate = measure_arc_length(path, reference_options);
  double worst_before = 0.0, worst_after = 0.0;
  for (int i = 1; i < 500; ++i) {
    const double s = coarse.length() * i / 500.0;
    const double u = coarse.parameter_at_length(s);
    const double polished = polish_parameter(coarse, path, s, u);
    worst_before = std::max(worst_before, std::abs(accurate.length_at_parameter(u) - s));
    worst_after = std::max(worst_after, std::abs(accurate.length_at_parameter(polished) - s));
  }
  INFO("nodes " << coarse.node_count() << " vs " << accurate.node_count() << "; error before " << worst_before
                << ", after " << worst_after);
  CHECK(coarse.node_count() * 4 < accurate.node_count());
  CHECK(worst_before > 1e-7 * coarse.length());
  CHECK(worst_after <= 1e-10 * coarse.length());
}

TEST_CASE("a straight Catmull-Rom path with uneven knot spacing has the closed-form s(u)", "[arc_length][path]") {
  // Points at x = 2u for unevenly spaced u: the non-uniform Catmull-Rom slopes are exact for
  // linear data, so x(u) = 2u·d and s(u) = 2u |d| = 2u (d a unit direction), length 10.
  const glm::dvec3 direction = glm::normalize(glm::dvec3(1, 2, -2));
  const std::vector<double> params{0.0, 0.3, 1.7, 2.0, 5.0};
  std::vector<glm::dvec3> points;
  for (double u : params) points.push_back(2.0 * u * direction);
  const Path path = Path::catmull_rom(points, params);
  for (ArcLengthMethod method : {ArcLengthMethod::adaptive, ArcLengthMethod::chords}) {
    ArcLengthOptions options;
    options.method = method;
    const ArcLengthTable table = measure_arc_length(path, options);
    CHECK(table.length() == Approx(10.0).epsilon(1e-13));
    for (std::size_t i = 0; i < table.segment_count(); ++i)
      CHECK(table.segment_length(i) == Approx(2.0 * (params[i + 1] - params[i])).epsilon(1e-13));
    for (int i = 0; i <= 100; ++i) {
      const double s = 10.0 * i / 100.0;
      CHECK(table.parameter_at_length(s) == Approx(s / 2.0).margin(1e-12));
    }
  }
}

TEST_CASE("chords: an edit re-measures exactly chords+1 points per changed segment", "[arc_length][path]") {
  Path path = Path::catmull_rom({{0, 0, 0}, {1, 2, 0}, {3, 2, 1}, {4, 0, 1}, {6, -1, 0}, {7, 1, 2}, {9, 1, 1}});
  ArcLengthOptions options;
  options.method = ArcLengthMethod::chords;
  ArcLengthTable table = measure_arc_length(path, options);
  CHECK(table.curve_evaluations() == 51 * path.segment_count());
  const SegmentRange changed = path.set_point(3, {4, 1, 3});
  const std::size_t before = table.curve_evaluations();
  remeasure_arc_length(table, path, changed);
  CHECK(table.curve_evaluations() - before == 51 * (changed.last - changed.first + 1));
  // Slopes across the splice are recomputed, so the table equals a fresh one exactly.
  const ArcLengthTable fresh = measure_arc_length(path, options);
  REQUIRE(table.node_count() == fresh.node_count());
  for (std::size_t k = 0; k < fresh.node_count(); ++k) {
    CHECK(table.nodes()[k].parameter == fresh.nodes()[k].parameter);
    CHECK(table.nodes()[k].length == Approx(fresh.nodes()[k].length).margin(1e-13));
    CHECK(table.nodes()[k].start_slope == Approx(fresh.nodes()[k].start_slope).margin(1e-12));
    CHECK(table.nodes()[k].end_slope == Approx(fresh.nodes()[k].end_slope).margin(1e-12));
  }
}
