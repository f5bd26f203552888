// Timing by parameter u(t) and the timing registry; retiming never changes the positions visited.
#include <catch2/catch.hpp>

#include <cmath>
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

TEST_CASE("changing a timing curve never changes the set of positions visited", "[timing]") {
  const Path path = Path::catmull_rom({{0, 0, 0}, {1, 3, 0}, {4, 3, 1}, {5, -1, 2}, {9, 0, 0}});
  // Two timings over the same frames and the same parameter range, very different in between.
  const std::vector<ParameterTiming> timings{
      ParameterTiming(Curve::from_values(std::vector<double>{0, 48}, std::vector<double>{0, 4}, SlopeRule::linear,
                                         Interpolation::linear)),
      timing_from({0, 5, 20, 40, 48}, {0, 0.2, 0.3, 3.9, 4})};
  const ParameterTiming& a = timings[0];
  const ParameterTiming& b = timings[1];
  // Every position under timing a is reached under timing b: find the frame t' with
  // b(t') = a(t) by bisection (b is monotone) and compare the positions.
  for (int i = 0; i <= 480; ++i) {
    const double t = 48.0 * i / 480.0;
    const double u = a.parameter_at(t);
    double low = 0.0, high = 48.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      const double middle = 0.5 * (low + high);
      (b.parameter_at(middle) < u ? low : high) = middle;
    }
    const glm::dvec3 under_a = path.position(u);
    const glm::dvec3 under_b = path.position(b.parameter_at(0.5 * (low + high)));
    CHECK(glm::length(under_a - under_b) <= 1e-9);
  }
  // And the ends of the motion are the same points.
  CHECK(glm::length(path.position(a.parameter_at(0.0)) - path.position(b.parameter_at(0.0))) == 0.0);
  CHECK(glm::length(path.position(a.parameter_at(48.0)) - path.position(b.parameter_at(48.0))) <= 1e-12);
}
