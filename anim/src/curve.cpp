#include "pace/anim/curve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "knot_checks.h"
#include "number_text.h"
#include "pace/anim/hermite.h"
#include "pace/anim/slopes.h"

namespace pace::anim {
namespace {

using detail::knot_label;
using detail::number_text;
using detail::require_known;
using detail::require_representable;

void validate_knot(std::span<const Knot> knots, std::size_t i) {
  const Knot& k = knots[i];
  require_representable(i, "time", k.time);
  require_representable(i, "value", k.value);
  require_representable(i, "in_slope", k.in_slope);
  require_representable(i, "out_slope", k.out_slope);
  require_known(i, k.rule);
  require_known(i, k.interpolation);
  if (k.rule == SlopeRule::user && !k.broken && k.in_slope != k.out_slope)
    throw std::invalid_argument(knot_label(i) + ": in_slope " + number_text(k.in_slope) + " differs from out_slope " +
                                number_text(k.out_slope) + " but the knot is not broken");
  if (i > 0 && !(k.time > knots[i - 1].time))
    throw std::invalid_argument(knot_label(i) + ": time " + number_text(k.time) + " is not after " + knot_label(i - 1) +
                                "'s time " + number_text(knots[i - 1].time));
  if (i > 0) detail::require_spacing(i, knots[i - 1].time, k.time);
}

// Saturates instead of overflowing, for linear extrapolation far outside the curve.
double saturate(double x) noexcept {
  constexpr double largest = std::numeric_limits<double>::max();
  return std::clamp(x, -largest, largest);
}

}  // namespace

Curve::Curve(std::vector<Knot> knots, Extrapolation before, Extrapolation after)
    : knots_(std::move(knots)), before_(before), after_(after) {
  if (knots_.empty()) throw std::invalid_argument("a curve needs at least 1 knot, got 0");
  require_known("before", before);
  require_known("after", after);
  for (std::size_t i = 0; i < knots_.size(); ++i) validate_knot(knots_, i);
  for (std::size_t i = 0; i < knots_.size(); ++i) apply_slope_rule(knots_, i);
  times_.reserve(knots_.size());
  for (const Knot& k : knots_) times_.push_back(k.time);
}

Curve Curve::from_values(std::span<const double> times, std::span<const double> values, SlopeRule rule,
                         Interpolation interpolation) {
  if (times.size() != values.size())
    throw std::invalid_argument("from_values: " + std::to_string(times.size()) + " times but " +
                                std::to_string(values.size()) + " values");
  std::vector<Knot> knots(times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    knots[i].time = times[i];
    knots[i].value = values[i];
    knots[i].rule = rule;
    knots[i].interpolation = interpolation;
  }
  return Curve(std::move(knots));
}

// ---- evaluation ------------------------------------------------------------------------------

std::size_t Curve::segment_at(double t) const noexcept {
  if (knots_.size() < 2) return 0;
  const auto after_t = std::upper_bound(times_.begin(), times_.end(), t);
  const auto index = static_cast<std::size_t>(after_t - times_.begin());
  return std::clamp<std::size_t>(index, 1, knots_.size() - 1) - 1;
}

// Galloping search forward from segment `from` (times_[from] <= t <= end_time()): brackets t with
// steps 1, 2, 4, ... then binary-searches the bracket, O(log distance) instead of O(log n).
std::size_t Curve::segment_forward_of(std::size_t from, double t) const noexcept {
  const std::size_t last_knot = knots_.size() - 1;
  std::size_t lo = from;  // times_[lo] <= t
  std::size_t step = 1;
  std::size_t hi = lo + step;
  while (hi < last_knot && times_[hi] <= t) {
    lo = hi;
    step *= 2;
    hi = lo + step;
  }
  hi = std::min(hi, last_knot);
  // First knot in (lo, hi) after t; none means t is in segment hi - 1 (or the last segment).
  const auto first = times_.begin() + static_cast<std::ptrdiff_t>(lo + 1);
  const auto end = times_.begin() + static_cast<std::ptrdiff_t>(hi);
  return static_cast<std::size_t>(std::upper_bound(first, end, t) - times_.begin()) - 1;
}

double Curve::segment_second_derivative(std::size_t segment, double t) const noexcept {
  const Knot& a = knots_[segment];
  const Knot& b = knots_[segment + 1];
  if (a.interpolation != Interpolation::hermite) return 0.0;
  return hermite(t, a.time, b.time, a.value, a.out_slope, b.value, b.in_slope).second;
}

CurveSample Curve::extrapolate_before(double t) const noexcept {
  const Knot& first = knots_.front();
  if (before_ == Extrapolation::held || first.in_slope == 0.0) return {first.value, 0.0};
  return {saturate(first.value + first.in_slope * (t - first.time)), first.in_slope};
}

CurveSample Curve::extrapolate_after(double t) const noexcept {
  const Knot& last = knots_.back();
  if (after_ == Extrapolation::held || last.out_slope == 0.0) return {last.value, 0.0};
  return {saturate(last.value + last.out_slope * (t - last.time)), last.out_slope};
}

CurveSample Curve::evaluate(double t) const noexcept {
  if (std::isnan(t)) t = start_time();
  if (t < start_time()) return extrapolate_before(t);
  if (t > end_time()) return extrapolate_after(t);
  if (knots_.size() == 1) return {knots_.front().value, 0.0};
  return evaluate_segment(segment_at(t), t);
}

// The cursor's own segment is handled inline in curve.h; this is everything else.
CurveSample Curve::evaluate_moving_cursor(double t, CurveCursor& cursor) const noexcept {
  if (std::isnan(t)) t = start_time();
  if (t < start_time()) return extrapolate_before(t);
  if (t > end_time()) return extrapolate_after(t);
  const std::size_t n = knots_.size();
  if (n == 1) return {knots_.front().value, 0.0};
  // t is inside [start, end]; segment i owns [t_i, t_{i+1}), the last one its end too.
  const auto owns = [&](std::size_t i) noexcept { return times_[i] <= t && (t < times_[i + 1] || i + 2 == n); };
  std::size_t i = cursor.segment;
  if (!(i + 1 < n && owns(i))) {
    if (i + 2 < n && owns(i + 1))
      ++i;
    else if (i + 1 < n && times_[i] <= t)
      i = segment_forward_of(i, t);
    else
      i = segment_at(t);
  }
  cursor.segment = i;
  return evaluate_segment(i, t);
}

double Curve::value(double t) const noexcept { return evaluate(t).value; }

CurveSample Curve::evaluate(double t, Side side) const noexcept {
  if (std::isnan(t)) t = start_time();
  const bool left = side == Side::left;
  // Outside, and at the ends from outside, the extrapolation decides.
  if (t < start_time() || (t == start_time() && left)) return extrapolate_before(t);
  if (t > end_time() || (t == end_time() && !left)) return extrapolate_after(t);
  if (knots_.size() == 1) return {knots_.front().value, 0.0};
  std::size_t segment = segment_at(t);
  // segment_at gives the segment starting at a knot; its left limit belongs to the one before.
  if (left && segment > 0 && t == times_[segment]) --segment;
  CurveSample sample = evaluate_segment(segment, t);
  // A step segment's formula jumps to the next value at its end; its limit there from the left is
  // still its start value.
  if (knots_[segment].interpolation == Interpolation::step && left && t == times_[segment + 1])
    sample.value = knots_[segment].value;
  return sample;
}

double Curve::second_derivative(double t) const noexcept {
  if (std::isnan(t) || knots_.size() == 1 || t < start_time() || t > end_time()) return 0.0;
  return segment_second_derivative(segment_at(t), t);
}

}  // namespace pace::anim
