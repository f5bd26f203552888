// The clamped uniform cubic B-spline against the Cox-de Boor recursion (an independent method),
// the uniform closed form, end conditions, C2 continuity and local control.
#include <catch2/catch.hpp>

#include <limits>
#include <random>
#include <string>
#include <vector>

#include "pace/anim/bspline.h"

using namespace pace::anim;

namespace {

// Clamped uniform knot vector for n control values, written out independently of the library.
std::vector<double> knot_vector(std::size_t n) {
  std::vector<double> u{0, 0, 0, 0};
  for (std::size_t j = 1; j + 3 < n; ++j) u.push_back(static_cast<double>(j));
  for (int j = 0; j < 4; ++j) u.push_back(static_cast<double>(n - 3));
  return u;
}

// Cox-de Boor recursion for basis N_{i,p}(u) and its derivative (half-open spans).
double basis(const std::vector<double>& u, std::size_t i, int p, double x) {
  if (p == 0) return u[i] <= x && x < u[i + 1] ? 1.0 : 0.0;
  double result = 0.0;
  const double left = u[i + p] - u[i];
  const double right = u[i + p + 1] - u[i + 1];
  if (left > 0) result += (x - u[i]) / left * basis(u, i, p - 1, x);
  if (right > 0) result += (u[i + p + 1] - x) / right * basis(u, i + 1, p - 1, x);
  return result;
}

double basis_derivative(const std::vector<double>& u, std::size_t i, int p, int order, double x) {
  if (order == 0) return basis(u, i, p, x);
  double result = 0.0;
  const double left = u[i + p] - u[i];
  const double right = u[i + p + 1] - u[i + 1];
  if (left > 0) result += p / left * basis_derivative(u, i, p - 1, order - 1, x);
  if (right > 0) result -= p / right * basis_derivative(u, i + 1, p - 1, order - 1, x);
  return result;
}

double reference(const std::vector<double>& control, int order, double x) {
  const std::vector<double> u = knot_vector(control.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < control.size(); ++i) sum += control[i] * basis_derivative(u, i, 3, order, x);
  return sum;
}

std::vector<double> random_controls(std::size_t n, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> value(-5.0, 5.0);
  std::vector<double> c(n);
  for (double& x : c) x = value(random);
  return c;
}

}  // namespace

TEST_CASE("B-spline value and derivatives match the Cox-de Boor recursion", "[bspline]") {
  for (std::size_t n : {4u, 5u, 6u, 7u, 12u}) {
    const std::vector<double> control = random_controls(n, static_cast<unsigned>(n));
    const BSpline spline(control);
    REQUIRE(spline.u_end() == static_cast<double>(n - 3));
    for (int j = 0; j < 200; ++j) {
      const double x = spline.u_end() * j / 200.0;  // [0, end): the recursion's half-open spans
      INFO("n " << n << " u " << x);
      const BSplineSample s = spline.evaluate(x);
      CHECK(s.value == Approx(reference(control, 0, x)).margin(1e-12));
      CHECK(s.first == Approx(reference(control, 1, x)).margin(1e-11));
      CHECK(s.second == Approx(reference(control, 2, x)).margin(1e-10));
    }
  }
}

TEST_CASE("interior B-spline segments follow the uniform cubic closed form", "[bspline]") {
  const std::vector<double> control = random_controls(11, 5);
  const BSpline spline(control);
  // Segments 2 .. n - 6 have six distinct surrounding knots: the uniform basis applies,
  // (1/6)[(1-s)^3, 3s^3 - 6s^2 + 4, -3s^3 + 3s^2 + 3s + 1, s^3] on P_j .. P_{j+3}.
  for (std::size_t j = 2; j + 6 <= control.size(); ++j) {
    for (double s : {0.0, 0.2, 0.5, 0.9}) {
      const double expected =
          ((1 - s) * (1 - s) * (1 - s) * control[j] + (3 * s * s * s - 6 * s * s + 4) * control[j + 1] +
           (-3 * s * s * s + 3 * s * s + 3 * s + 1) * control[j + 2] + s * s * s * control[j + 3]) /
          6.0;
      CHECK(spline.evaluate(static_cast<double>(j) + s).value == Approx(expected).margin(1e-12));
    }
  }
}

TEST_CASE("a clamped B-spline interpolates its end values with end tangents 3 dP", "[bspline]") {
  const std::vector<double> control{1.0, 4.0, -2.0, 0.5, 3.0, 2.0};
  const BSpline spline(control);
  CHECK(spline.evaluate(0.0).value == Approx(1.0).margin(1e-15));
  CHECK(spline.evaluate(3.0).value == Approx(2.0).margin(1e-15));
  CHECK(spline.evaluate(0.0).first == Approx(3.0 * (4.0 - 1.0)));
  CHECK(spline.evaluate(3.0).first == Approx(3.0 * (2.0 - 3.0)));
}

TEST_CASE("a B-spline is C2 at every interior knot", "[bspline]") {
  const std::vector<double> control = random_controls(10, 77);
  const BSpline spline(control);
  for (std::size_t j = 1; j < spline.segment_count(); ++j) {
    const double u = static_cast<double>(j);
    const BSplineSample left = spline.evaluate_segment(j - 1, u);
    const BSplineSample right = spline.evaluate_segment(j, u);
    INFO("knot u = " << u);
    CHECK(left.value == Approx(right.value).margin(1e-12));
    CHECK(left.first == Approx(right.first).margin(1e-12));
    CHECK(left.second == Approx(right.second).margin(1e-11));
  }
}

TEST_CASE("a B-spline is discontinuous in its third derivative in general", "[bspline]") {
  // Guards the C2 test against a spline that is secretly one polynomial: the second derivative's
  // slope (third derivative) jumps at knots.
  const std::vector<double> control{0, 0, 0, 6, 0, 0, 0};
  const BSpline spline(control);
  const double h = 1e-3;
  const double left = (spline.evaluate_segment(1, 2.0).second - spline.evaluate_segment(1, 2.0 - h).second) / h;
  const double right = (spline.evaluate_segment(2, 2.0 + h).second - spline.evaluate_segment(2, 2.0).second) / h;
  CHECK(std::abs(left - right) > 1.0);
}

TEST_CASE("a B-spline approximates rather than interpolates interior controls", "[bspline]") {
  const std::vector<double> control{0.0, 3.0, -3.0, 3.0, -3.0, 0.0};
  const BSpline spline(control);
  double highest = -1e9;
  for (int j = 0; j <= 300; ++j) highest = std::max(highest, spline.evaluate(3.0 * j / 300.0).value);
  CHECK(highest < 2.0);  // never reaches the control value 3
}

TEST_CASE("controls at the Greville abscissae reproduce u (linear precision)", "[bspline]") {
  const std::size_t n = 8;
  const std::vector<double> u = knot_vector(n);
  std::vector<double> greville(n);
  for (std::size_t i = 0; i < n; ++i) greville[i] = (u[i + 1] + u[i + 2] + u[i + 3]) / 3.0;
  const BSpline spline(greville);
  for (int j = 0; j <= 50; ++j) {
    const double x = spline.u_end() * j / 50.0;
    CHECK(spline.evaluate(x).value == Approx(x).margin(1e-13));
    CHECK(spline.evaluate(x).first == Approx(1.0).margin(1e-13));
    CHECK(spline.evaluate(x).second == Approx(0.0).margin(1e-12));
  }
}

TEST_CASE("editing a control value changes only segments i - 3 .. i", "[bspline]") {
  const std::vector<double> control = random_controls(12, 3);
  const struct {
    std::size_t control, first, last;
  } table[] = {{0, 0, 0}, {2, 0, 2}, {5, 2, 5}, {10, 7, 8}, {11, 8, 8}};
  for (const auto& row : table) {
    INFO("control " << row.control);
    const BSpline before(control);
    BSpline after = before;
    const SegmentRange range = after.set_control_value(row.control, control[row.control] + 1.0);
    CHECK(range.first == row.first);
    CHECK(range.last == row.last);
    for (std::size_t s = 0; s < before.segment_count(); ++s) {
      bool differs = false;
      for (double f : {0.1, 0.5, 0.9}) {
        const double x = static_cast<double>(s) + f;
        differs = differs || before.evaluate(x).value != after.evaluate(x).value;
      }
      CHECK(differs == range.contains(s));
    }
    // The edited spline equals one built from the edited controls.
    std::vector<double> edited = control;
    edited[row.control] += 1.0;
    const BSpline rebuilt(edited);
    for (double x = 0.0; x <= rebuilt.u_end(); x += 0.37) {
      CHECK(after.evaluate(x).first == Approx(rebuilt.evaluate(x).first).margin(1e-12));
      CHECK(after.evaluate(x).second == Approx(rebuilt.evaluate(x).second).margin(1e-12));
    }
  }
}

TEST_CASE("B-spline evaluation clamps u and never throws", "[bspline]") {
  const BSpline spline(std::vector<double>{1, 2, 3, 4, 5});
  CHECK(spline.evaluate(-10.0).value == spline.evaluate(0.0).value);
  CHECK(spline.evaluate(1e300).value == spline.evaluate(2.0).value);
  CHECK(spline.evaluate(std::numeric_limits<double>::quiet_NaN()).value == 1.0);
  CHECK(std::isfinite(spline.evaluate(std::numeric_limits<double>::infinity()).second));
}

TEST_CASE("bad B-spline controls throw std::invalid_argument naming them", "[bspline]") {
  const auto message = [](std::vector<double> c) -> std::string {
    try {
      BSpline spline(std::move(c));
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no exception)";
  };
  CHECK(message({1, 2, 3}) == "a cubic B-spline needs at least 4 control values, got 3");
  CHECK(message({1, 2, std::numeric_limits<double>::quiet_NaN(), 4}) == "control value 2: nan is not finite");
  BSpline spline(std::vector<double>{1, 2, 3, 4});
  CHECK_THROWS_AS(spline.set_control_value(4, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(spline.set_control_value(1, std::numeric_limits<double>::infinity()), std::invalid_argument);
}
