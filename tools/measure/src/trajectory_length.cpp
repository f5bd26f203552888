#include "pace/measure/trajectory_length.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "pace/anim/gauss_legendre.h"

namespace pace::measure {
namespace {

// Each smooth piece starts as sub-intervals of at most a quarter frame (and at least two), so that
// no oscillation hides between the quadrature's nodes.
constexpr double max_sub_interval = 0.25;
constexpr int min_sub_intervals = 2;
constexpr int max_sub_intervals = 64;
// Fourth-order central differences over this fraction of a sub-interval: their truncation error
// (h⁴) and rounding error (1e-16 / h) both stay below 1e-11 of the speed.
constexpr double relative_step = 1e-3;
// Bisection levels of the quadrature below a sub-interval: enough to pin a turning point (where
// the speed has a kink) to well below 1e-9 of the length, and a bound on work.
constexpr int max_depth = 12;
// Lengths below this fraction of the positions' magnitude are rounding noise, not motion: the
// tolerance never asks for more, per sub-interval (the central differences' rounding error there
// is about 1e-16 / relative_step of the magnitude, whatever the sub-interval's width).
constexpr double noise_floor = 1e-12;
// Pieces shorter than this (frames) are measured by their chord: keys written as float seconds land
// a hair off their frames, and a sliver of a piece between a frame and its key holds no motion
// worth a quadrature.
constexpr double min_piece = 1e-6;

double before(double t) noexcept { return std::nextafter(t, -std::numeric_limits<double>::infinity()); }

}  // namespace

double trajectory_length(const std::function<glm::dvec3(double)>& p, double t0, double t1,
                         std::span<const double> breakpoints, double relative_tolerance) {
  // t in frames (any unit works; the sub-interval size assumes motion keyed at most every frame).
  if (!(t1 > t0)) return 0.0;
  // Pieces [a, b): from each start to just before the next breakpoint (or t1).
  std::vector<double> starts{t0};
  for (const double b : breakpoints)
    if (b > t0 && b < t1 && b > starts.back()) starts.push_back(b);
  std::vector<double> ends(starts.begin() + 1, starts.end());
  ends.push_back(t1);

  const auto sub_intervals_of = [](double a, double b) {
    return std::clamp(static_cast<int>(std::ceil((b - a) / max_sub_interval)), min_sub_intervals, max_sub_intervals);
  };
  // A first estimate sets the tolerance: chords over the sub-intervals, and the jumps.
  double estimate = 0, jumps = 0, magnitude = 0;
  for (std::size_t k = 0; k < ends.size(); ++k) {
    const double a = starts[k], b = ends[k];
    const int sub_intervals = sub_intervals_of(a, b);
    glm::dvec3 previous = p(a);
    for (int i = 1; i <= sub_intervals; ++i) {
      const glm::dvec3 here = p(i == sub_intervals ? before(b) : a + (b - a) * i / sub_intervals);
      estimate += glm::distance(previous, here);
      magnitude = std::max(magnitude, glm::length(here));
      previous = here;
    }
    jumps += glm::distance(p(b), previous);
  }
  if (!(estimate > noise_floor * magnitude) || !std::isfinite(estimate)) return jumps + estimate;

  // Within a piece p is smooth: integrate the speed |p'(t)| by adaptive Gauss–Legendre, p' by a
  // central difference that stays inside the piece (the rule's nodes are interior).
  const double tolerance_per_time = relative_tolerance * estimate / (t1 - t0);
  const double floor = noise_floor * (magnitude + estimate);
  double length = jumps;
  for (std::size_t k = 0; k < ends.size(); ++k) {
    const double a = starts[k], b = ends[k];
    if (b - a < min_piece) {
      length += glm::distance(p(a), p(before(b)));
      continue;
    }
    const int sub_intervals = sub_intervals_of(a, b);
    const double width = (b - a) / sub_intervals;
    const auto speed = [&](double t) {
      const double step = std::min({relative_step * width, 0.25 * (t - a), 0.25 * (b - t)});
      if (!(step > 0)) return 0.0;
      const glm::dvec3 near = p(t + step) - p(t - step);
      const glm::dvec3 far = p(t + 2 * step) - p(t - 2 * step);
      return glm::length(8.0 * near - far) / (12 * step);
    };
    for (int i = 0; i < sub_intervals; ++i) {
      const double from = a + width * i, to = i + 1 == sub_intervals ? b : a + width * (i + 1);
      const double tolerance = std::max(tolerance_per_time * (to - from), floor);
      length += anim::integrate_adaptive<5>(speed, from, to, tolerance, max_depth).value;
    }
  }
  return length;
}

}  // namespace pace::measure
