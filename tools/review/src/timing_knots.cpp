#include "timing_knots.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace pace::review {
namespace {

double fraction_at(const anim::PositionMotion& motion, double t) noexcept {
  const double length = motion.length();
  return length > 0 ? motion.s_at_time(t) / length : 0.0;
}

// The time where `knots`' curve is furthest from `fraction`, and that distance.
std::pair<double, double> worst_error(const std::function<double(double)>& fraction,
                                      const std::vector<anim::DistanceKnot>& knots, anim::FrameInterval interval) {
  const anim::DistanceTiming curve = anim::DistanceTiming::distance_curve(knots);
  const int checks = std::max(1, static_cast<int>(std::ceil((interval.end - interval.start) * knot_checks_per_frame)));
  double worst = 0, where = interval.start;
  for (int k = 0; k <= checks; ++k) {
    const double t = interval.start + (interval.end - interval.start) * k / checks;
    const double error = std::abs(curve.progress(t, 1.0) - fraction(t));
    if (error > worst) {
      worst = error;
      where = t;
    }
  }
  return {where, worst};
}

}  // namespace

std::vector<anim::DistanceKnot> timing_knots(const anim::PositionMotion& motion, anim::FrameInterval interval) {
  const anim::DistanceTiming& timing = motion.timing();
  if (const anim::Curve* own = timing.distance_curve()) {
    std::vector<anim::DistanceKnot> knots;
    const bool absolute = timing.unit() == anim::DistanceUnit::absolute;
    for (const auto& knot : own->knots()) {
      const double fraction = absolute ? (motion.length() > 0 ? knot.value / motion.length() : 0.0) : knot.value;
      knots.push_back({knot.time, std::clamp(fraction, 0.0, 1.0)});
    }
    return knots;
  }
  return knots_reproducing([&](double t) { return fraction_at(motion, t); }, interval);
}

std::vector<anim::DistanceKnot> knots_reproducing(const std::function<double(double)>& fraction,
                                                  anim::FrameInterval interval) {
  std::vector<anim::DistanceKnot> knots = {{interval.start, fraction(interval.start)},
                                           {interval.end, fraction(interval.end)}};
  if (!(interval.end > interval.start)) return {knots.front()};
  while (static_cast<int>(knots.size()) < max_converted_knots) {
    const auto [where, error] = worst_error(fraction, knots, interval);
    if (error <= knot_tolerance) break;
    // A whole frame when that is a new knot time, else the worst point itself.
    double t = std::round(where);
    const auto taken = [&](double time) {
      return std::any_of(knots.begin(), knots.end(),
                         [&](const anim::DistanceKnot& k) { return std::abs(k.time - time) < 1e-6; });
    };
    if (t <= interval.start || t >= interval.end || taken(t)) t = where;
    if (taken(t)) break;
    const auto at = std::lower_bound(knots.begin(), knots.end(), t,
                                     [](const anim::DistanceKnot& k, double time) { return k.time < time; });
    knots.insert(at, {t, fraction(t)});
  }
  return knots;
}

}  // namespace pace::review
