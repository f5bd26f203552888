// measure::world_deviation_from_timing, the figure `pace retime` refuses a futile retime by
// (pace/measure/retime_figures.h), against hand-worked steps: for constant speed it is the cv of the
// steps (population std / mean); for an ease, steps exactly as the timing asks give 0, and a
// constant-speed motion measured against a sine ease gives the RMS of the closed form's differences.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "pace/anim/distance_timing.h"
#include "pace/measure/retime_figures.h"

namespace {

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

// Samples at frames 0..n with the given steps between them (the last sample's step is 0).
pace::measure::ObjectSpeed speed_with_steps(const std::vector<double>& steps) {
  pace::measure::ObjectSpeed speed;
  for (std::size_t i = 0; i <= steps.size(); ++i) {
    pace::measure::SpeedSample sample;
    sample.frame = static_cast<int>(i);
    sample.step = i < steps.size() ? steps[i] : 0.0;
    speed.samples.push_back(sample);
  }
  return speed;
}

}  // namespace

TEST_CASE("retime figures: the deviation from constant speed is the cv of the steps") {
  // Steps 1, 2, 3, 6: mean 3, population variance (4 + 1 + 0 + 9) / 4 = 3.5, cv √3.5 / 3.
  const auto timing = pace::anim::DistanceTiming::constant_speed({0, 4});
  CHECK_THAT(pace::measure::world_deviation_from_timing(speed_with_steps({1, 2, 3, 6}), timing),
             WithinRel(std::sqrt(3.5) / 3, 1e-12));
  CHECK(pace::measure::world_deviation_from_timing(speed_with_steps({0, 0, 0}), timing) == 0);
  CHECK(pace::measure::world_deviation_from_timing(speed_with_steps({}), timing) == 0);
}

TEST_CASE("retime figures: the deviation from a sine ease, by its closed form (1 - cos pi x) / 2") {
  const int frames = 8;
  const auto timing = pace::anim::DistanceTiming::sine_ease({0, frames});
  const auto progress = [&](int f) { return (1 - std::cos(std::numbers::pi * f / frames)) / 2; };
  std::vector<double> eased, even;
  for (int f = 0; f < frames; ++f) {
    eased.push_back(5 * (progress(f + 1) - progress(f)));
    even.push_back(5.0 / frames);
  }
  CHECK_THAT(pace::measure::world_deviation_from_timing(speed_with_steps(eased), timing), WithinAbs(0, 1e-12));
  // Even steps against the ease: RMS of (5/8 − 5 Δp) over the mean 5/8.
  double squares = 0;
  for (int f = 0; f < frames; ++f) squares += std::pow(5.0 / frames - 5 * (progress(f + 1) - progress(f)), 2);
  CHECK_THAT(pace::measure::world_deviation_from_timing(speed_with_steps(even), timing),
             WithinRel(std::sqrt(squares / frames) / (5.0 / frames), 1e-12));
}
