// Timing by parameter u(t) and the timing registry; retiming never changes the positions visited.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

#include <glm/geometric.hpp>

#include "pace/anim/path.h"
#include "pace/anim/timing.h"

using namespace pace::anim;

namespace {

ParameterTiming timing_from(std::vector<double> times, std::vector<double> parameters) {
  return ParameterTiming(Curve::from_values(times, parameters, SlopeRule::monotone));
}

}  // namespace

TEST_CASE("the default parameter timing is the identity", "[timing]") {
  const ParameterTiming identity;
  CHECK(identity.is_identity());
  CHECK(identity.curve() == nullptr);
  for (double t : {-3.0, 0.0, 2.5, 100.0}) CHECK(identity.parameter_at(t) == t);
  CHECK(identity.parameter_at(NAN) == 0.0);
}

TEST_CASE("a timing curve maps frames to the parameter through its knots", "[timing]") {
  const ParameterTiming timing = timing_from({0, 10, 40}, {0, 2, 3});
  CHECK_FALSE(timing.is_identity());
  CHECK(timing.parameter_at(0.0) == Approx(0.0).margin(1e-15));
  CHECK(timing.parameter_at(10.0) == Approx(2.0).epsilon(1e-15));
  CHECK(timing.parameter_at(40.0) == Approx(3.0).epsilon(1e-15));
  CHECK(timing.parameter_at(100.0) == Approx(3.0).epsilon(1e-15));  // held after the last knot
}

TEST_CASE("the registry resolves empty names to the global timing and named ones by name", "[timing]") {
  TimingRegistry registry;
  CHECK(registry.global().is_identity());
  CHECK(registry.contains(""));
  CHECK(&registry.find("") == &registry.global());

  registry.set("wings", timing_from({0, 10}, {0, 4}));
  registry.set("", timing_from({0, 10}, {0, 2}));
  CHECK(registry.find("").parameter_at(10.0) == Approx(2.0));
  CHECK(registry.find("wings").parameter_at(10.0) == Approx(4.0));
  CHECK(registry.contains("wings"));
  CHECK_FALSE(registry.contains("tail"));
  CHECK_THROWS_WITH(registry.find("tail"), Catch::Contains("\"tail\""));

  registry.set("arms", ParameterTiming());
  CHECK(registry.names() == std::vector<std::string>{"arms", "wings"});

  // Channels bind by name (shared by a group) or carry their own.
  TimingBinding shared{"wings", std::nullopt};
  TimingBinding global{};
  TimingBinding own{"wings", timing_from({0, 10}, {0, 8})};
  CHECK(registry.resolve(shared).parameter_at(10.0) == Approx(4.0));
  CHECK(registry.resolve(global).parameter_at(10.0) == Approx(2.0));
  CHECK(registry.resolve(own).parameter_at(10.0) == Approx(8.0));

  CHECK(registry.remove("wings"));
  CHECK_FALSE(registry.remove("wings"));
  CHECK_THROWS_AS(registry.resolve(shared), std::invalid_argument);
  CHECK(registry.remove(""));
  CHECK(registry.global().is_identity());
}

namespace {

// A Hermite path through five points at u = 0..4 with the given tangents dx/du, written out here.
const glm::dvec3 hermite_points[] = {{0, 0, 0}, {1, 3, 0}, {4, 3, 1}, {5, -1, 2}, {9, 0, 0}};
const glm::dvec3 hermite_tangents[] = {{1, 2, 0}, {2, 1, 0}, {2, -1, 1}, {1, -2, 0}, {3, 1, -1}};

glm::dvec3 hermite_reference(double u) {
  const int i = std::clamp(static_cast<int>(std::floor(u)), 0, 3);
  const double x = u - i, x2 = x * x, x3 = x2 * x;
  return (2 * x3 - 3 * x2 + 1) * hermite_points[i] + (x3 - 2 * x2 + x) * hermite_tangents[i] +
         (-2 * x3 + 3 * x2) * hermite_points[i + 1] + (x3 - x2) * hermite_tangents[i + 1];
}

// Piecewise-linear u(t) through (0, 0), (5, 0.2), (20, 0.3), (40, 3.9), (48, 4), by hand, and its inverse.
const double knot_t[] = {0, 5, 20, 40, 48}, knot_u[] = {0, 0.2, 0.3, 3.9, 4};
double broken_line(const double* from, const double* to, double value) {
  int k = 0;
  while (k < 3 && value > from[k + 1]) ++k;
  return to[k] + (to[k + 1] - to[k]) * (value - from[k]) / (from[k + 1] - from[k]);
}

}  // namespace

TEST_CASE("retiming changes when a position is reached, never which: u(t) and x(u) against hand references",
          "[timing]") {
  const Path path = Path::hermite({std::begin(hermite_points), std::end(hermite_points)},
                                  {std::begin(hermite_tangents), std::end(hermite_tangents)});
  const ParameterTiming even(Curve::from_values(std::vector<double>{0, 48}, std::vector<double>{0, 4},
                                                SlopeRule::linear, Interpolation::linear));
  const ParameterTiming uneven(Curve::from_values(std::vector<double>(std::begin(knot_t), std::end(knot_t)),
                                                  std::vector<double>(std::begin(knot_u), std::end(knot_u)),
                                                  SlopeRule::linear, Interpolation::linear));
  for (int i = 0; i <= 480; ++i) {
    const double t = 0.1 * i;
    INFO("t = " << t);
    // Each timing shows x(u(t)) with u(t) as drawn by hand.
    CHECK(even.parameter_at(t) == Approx(t / 12).margin(1e-14));
    CHECK(uneven.parameter_at(t) == Approx(broken_line(knot_t, knot_u, t)).margin(1e-14));
    CHECK(glm::length(path.position(uneven.parameter_at(t)) - hermite_reference(broken_line(knot_t, knot_u, t))) <=
          1e-12);
    // What the even timing shows at t, the uneven one shows at the frame its own u reaches t / 12.
    const double later = broken_line(knot_u, knot_t, t / 12);
    CHECK(glm::length(path.position(uneven.parameter_at(later)) - path.position(even.parameter_at(t))) <= 1e-12);
    CHECK(glm::length(path.position(even.parameter_at(t)) - hermite_reference(t / 12)) <= 1e-12);
  }
}
