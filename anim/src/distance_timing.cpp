#include "pace/anim/distance_timing.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "number_text.h"

namespace pace::anim {

namespace {

using detail::number_text;

double clamp_unit(double x) noexcept { return std::clamp(x, 0.0, 1.0); }

}  // namespace

std::string_view distance_timing_kind_name(DistanceTimingKind kind) noexcept {
  const auto index = static_cast<std::size_t>(kind);
  return index < distance_timing_kind_names.size() ? distance_timing_kind_names[index] : "unknown";
}

std::optional<DistanceTimingKind> distance_timing_kind_from_name(std::string_view name) noexcept {
  for (std::size_t i = 0; i < distance_timing_kind_names.size(); ++i)
    if (distance_timing_kind_names[i] == name) return static_cast<DistanceTimingKind>(i);
  return std::nullopt;
}

void FrameInterval::validate() const {
  if (!std::isfinite(start) || !std::isfinite(end))
    throw std::invalid_argument("frame interval [" + number_text(start) + ", " + number_text(end) + "] is not finite");
  if (end < start)
    throw std::invalid_argument("frame interval [" + number_text(start) + ", " + number_text(end) +
                                "]: end is before start");
}

double sine_ease_progress(double x) noexcept { return 0.5 * (1.0 - std::cos(std::numbers::pi * clamp_unit(x))); }

double acceleration_ease_progress(double x, double ease_in_end, double ease_out_start) noexcept {
  x = clamp_unit(x);
  const double k1 = ease_in_end, k2 = ease_out_start;
  const double top_speed = 2.0 / (1.0 + k2 - k1);     // v0, so that progress(1) = 1
  if (x < k1) return top_speed * x * x / (2.0 * k1);  // x < k1 implies k1 > 0
  if (x <= k2) return top_speed * (0.5 * k1 + (x - k1));
  const double into_ease_out = x - k2;  // x > k2 implies k2 < 1
  const double progress =
      top_speed * (0.5 * k1 + (k2 - k1) + into_ease_out * (1.0 - into_ease_out / (2.0 * (1.0 - k2))));
  return std::min(progress, 1.0);
}

DistanceTiming DistanceTiming::constant_speed(FrameInterval frames) {
  frames.validate();
  DistanceTiming timing;
  timing.kind_ = DistanceTimingKind::constant_speed;
  timing.frames_ = frames;
  timing.inverse_duration_ = frames.end > frames.start ? 1.0 / (frames.end - frames.start) : 0.0;
  return timing;
}

DistanceTiming DistanceTiming::sine_ease(FrameInterval frames) {
  DistanceTiming timing = constant_speed(frames);
  timing.kind_ = DistanceTimingKind::sine_ease;
  return timing;
}

DistanceTiming DistanceTiming::acceleration_ease(FrameInterval frames, double ease_in_end, double ease_out_start) {
  if (!std::isfinite(ease_in_end) || !std::isfinite(ease_out_start) || ease_in_end < 0.0 ||
      ease_in_end > ease_out_start || ease_out_start > 1.0)
    throw std::invalid_argument("acceleration ease: need 0 <= ease_in_end (k1) <= ease_out_start (k2) <= 1, got k1 = " +
                                number_text(ease_in_end) + ", k2 = " + number_text(ease_out_start));
  DistanceTiming timing = constant_speed(frames);
  timing.kind_ = DistanceTimingKind::acceleration_ease;
  timing.ease_in_end_ = ease_in_end;
  timing.ease_out_start_ = ease_out_start;
  return timing;
}

DistanceTiming DistanceTiming::parametric(FrameInterval frames) {
  DistanceTiming timing = constant_speed(frames);
  timing.kind_ = DistanceTimingKind::parametric;
  return timing;
}

DistanceTiming DistanceTiming::distance_curve(const std::vector<DistanceKnot>& knots, DistanceUnit unit) {
  if (knots.empty()) throw std::invalid_argument("distance-time curve: needs at least one knot");
  if (unit != DistanceUnit::fraction_of_length && unit != DistanceUnit::absolute)
    throw std::invalid_argument("distance-time curve: unknown distance unit");
  std::vector<double> times, distances;
  times.reserve(knots.size());
  distances.reserve(knots.size());
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const DistanceKnot& knot = knots[i];
    const std::string label = "distance-time knot " + std::to_string(i);
    if (!std::isfinite(knot.time))
      throw std::invalid_argument(label + ": time " + number_text(knot.time) + " is not finite");
    if (!std::isfinite(knot.distance))
      throw std::invalid_argument(label + ": distance " + number_text(knot.distance) + " is not finite");
    if (knot.distance < 0.0)
      throw std::invalid_argument(label + ": distance " + number_text(knot.distance) + " is negative");
    if (unit == DistanceUnit::fraction_of_length && knot.distance > 1.0)
      throw std::invalid_argument(label + ": distance " + number_text(knot.distance) +
                                  " is more than 1 (the whole length)");
    if (i > 0 && !(knot.time > knots[i - 1].time))
      throw std::invalid_argument(label + ": time " + number_text(knot.time) + " is not after knot " +
                                  std::to_string(i - 1) + "'s time " + number_text(knots[i - 1].time));
    if (i > 0 && knot.distance < knots[i - 1].distance)
      throw std::invalid_argument(label + ": distance " + number_text(knot.distance) + " is less than knot " +
                                  std::to_string(i - 1) + "'s distance " + number_text(knots[i - 1].distance) +
                                  " (distance along a path must not decrease)");
    times.push_back(knot.time);
    distances.push_back(knot.distance);
  }
  DistanceTiming timing;
  timing.kind_ = DistanceTimingKind::distance_curve;
  timing.frames_ = {times.front(), times.back()};
  timing.inverse_duration_ = times.size() > 1 ? 1.0 / (times.back() - times.front()) : 0.0;
  timing.unit_ = unit;
  // Monotone slopes keep each Hermite piece within its knot values, so distance never decreases;
  // held extrapolation clamps outside the knots.
  timing.curve_ = Curve::from_values(times, distances, SlopeRule::monotone, Interpolation::hermite);
  return timing;
}

double DistanceTiming::normalised_time(double t) const noexcept {
  if (!(t > frames_.start)) return 0.0;  // NaN reads as the start
  if (inverse_duration_ == 0.0) return 1.0;
  return clamp_unit((t - frames_.start) * inverse_duration_);
}

double DistanceTiming::progress_rate(double t, double path_length, Side side) const noexcept {
  if (std::isnan(t)) return 0.0;
  if (kind_ == DistanceTimingKind::distance_curve) {
    const CurveSample distance = curve_->evaluate(t, side);
    const double scale = unit_ == DistanceUnit::fraction_of_length ? 1.0 : path_length;
    if (!(scale > 0.0)) return 0.0;
    // progress is clamped to [0, 1]: where the clamp holds it (or takes over on this side), no rate.
    const double progress = distance.value / scale;
    const bool clamped_above = progress > 1.0 || (progress == 1.0 && (side == Side::right) == (distance.slope > 0.0));
    return clamped_above ? 0.0 : distance.slope / scale;
  }
  // The one-sided neighbourhood of t must lie inside (start, end); progress is held outside.
  const bool inside =
      side == Side::right ? (t >= frames_.start && t < frames_.end) : (t > frames_.start && t <= frames_.end);
  if (!inside || inverse_duration_ == 0.0) return 0.0;
  const double x = clamp_unit((t - frames_.start) * inverse_duration_);
  double rate_in_x = 1.0;  // d progress / dx, x the normalised time
  switch (kind_) {
    case DistanceTimingKind::constant_speed:
    case DistanceTimingKind::parametric:
    case DistanceTimingKind::distance_curve: break;
    case DistanceTimingKind::sine_ease: rate_in_x = 0.5 * std::numbers::pi * std::sin(std::numbers::pi * x); break;
    case DistanceTimingKind::acceleration_ease: {
      // Speed rises linearly to v0 over [0, k1], holds, falls linearly to 0 over [k2, 1]: continuous.
      const double k1 = ease_in_end_, k2 = ease_out_start_;
      const double top_speed = 2.0 / (1.0 + k2 - k1);
      if (x < k1)
        rate_in_x = top_speed * x / k1;
      else if (x <= k2)
        rate_in_x = top_speed;
      else
        rate_in_x = top_speed * (1.0 - x) / (1.0 - k2);
      break;
    }
  }
  return rate_in_x * inverse_duration_;
}

double DistanceTiming::progress(double t, double path_length) const noexcept {
  switch (kind_) {
    case DistanceTimingKind::constant_speed:
    case DistanceTimingKind::parametric: return normalised_time(t);
    case DistanceTimingKind::sine_ease: return sine_ease_progress(normalised_time(t));
    case DistanceTimingKind::acceleration_ease:
      return acceleration_ease_progress(normalised_time(t), ease_in_end_, ease_out_start_);
    case DistanceTimingKind::distance_curve: {
      const double distance = curve_->value(std::isnan(t) ? frames_.start : t);
      if (unit_ == DistanceUnit::fraction_of_length) return clamp_unit(distance);
      return path_length > 0.0 ? clamp_unit(distance / path_length) : 0.0;
    }
  }
  return 0.0;
}

}  // namespace pace::anim
