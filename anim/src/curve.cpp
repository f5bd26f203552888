#include "pace/anim/curve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "number_text.h"
#include "pace/anim/hermite.h"
#include "pace/anim/slopes.h"

namespace pace::anim {
namespace {

using detail::number_text;

std::string knot_label(std::size_t i) { return "knot " + std::to_string(i); }

void require_finite(std::size_t knot, const char* what, double x) {
  if (!std::isfinite(x))
    throw std::invalid_argument(knot_label(knot) + ": " + what + " " + number_text(x) +
                                " is not finite");
}

void require_known(std::size_t knot, SlopeRule rule) {
  if (static_cast<unsigned>(rule) > static_cast<unsigned>(SlopeRule::user))
    throw std::invalid_argument(knot_label(knot) + ": unknown slope rule " +
                                std::to_string(static_cast<int>(rule)));
}

void require_known(std::size_t knot, Interpolation interpolation) {
  if (static_cast<unsigned>(interpolation) > static_cast<unsigned>(Interpolation::step))
    throw std::invalid_argument(knot_label(knot) + ": unknown interpolation " +
                                std::to_string(static_cast<int>(interpolation)));
}

void require_known(const char* side, Extrapolation extrapolation) {
  if (static_cast<unsigned>(extrapolation) > static_cast<unsigned>(Extrapolation::linear))
    throw std::invalid_argument(std::string("unknown extrapolation ") +
                                std::to_string(static_cast<int>(extrapolation)) + " " + side);
}

void validate_knot(std::span<const Knot> knots, std::size_t i) {
  const Knot& k = knots[i];
  require_finite(i, "time", k.time);
  require_finite(i, "value", k.value);
  require_finite(i, "in_slope", k.in_slope);
  require_finite(i, "out_slope", k.out_slope);
  require_known(i, k.rule);
  require_known(i, k.interpolation);
  if (k.rule == SlopeRule::user && !k.broken && k.in_slope != k.out_slope)
    throw std::invalid_argument(knot_label(i) + ": in_slope " + number_text(k.in_slope) +
                                " differs from out_slope " + number_text(k.out_slope) +
                                " but the knot is not broken");
  if (i > 0 && !(k.time > knots[i - 1].time))
    throw std::invalid_argument(knot_label(i) + ": time " + number_text(k.time) +
                                " is not after " + knot_label(i - 1) + "'s time " +
                                number_text(knots[i - 1].time));
}

// Saturates instead of overflowing, for linear extrapolation far outside the curve.
double saturate(double x) noexcept {
  constexpr double largest = std::numeric_limits<double>::max();
  return std::clamp(x, -largest, largest);
}

// The data that determines one segment's shape; equal data, equal shape.
bool same_shape(const Knot& a0, const Knot& a1, const Knot& b0, const Knot& b1) noexcept {
  if (a0.time != b0.time || a1.time != b1.time || a0.value != b0.value || a1.value != b1.value ||
      a0.interpolation != b0.interpolation)
    return false;
  if (a0.interpolation != Interpolation::hermite) return true;  // slopes do not shape lines, steps
  return a0.out_slope == b0.out_slope && a1.in_slope == b1.in_slope;
}

// Segments [lo, hi] clamped to the valid segment indices of a curve with `segments` segments.
SegmentRange clamp_range(std::ptrdiff_t lo, std::ptrdiff_t hi, std::size_t segments) noexcept {
  if (segments == 0) return SegmentRange::none();
  lo = std::max<std::ptrdiff_t>(lo, 0);
  hi = std::min<std::ptrdiff_t>(hi, static_cast<std::ptrdiff_t>(segments) - 1);
  if (hi < lo) return SegmentRange::none();
  return {static_cast<std::size_t>(lo), static_cast<std::size_t>(hi)};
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

Curve Curve::from_values(std::span<const double> times, std::span<const double> values,
                         SlopeRule rule, Interpolation interpolation) {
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
  const auto owns = [&](std::size_t i) noexcept {
    return times_[i] <= t && (t < times_[i + 1] || i + 2 == n);
  };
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

double Curve::second_derivative(double t) const noexcept {
  if (std::isnan(t) || knots_.size() == 1 || t < start_time() || t > end_time()) return 0.0;
  return segment_second_derivative(segment_at(t), t);
}

// ---- editing ---------------------------------------------------------------------------------

void Curve::check_knot_index(std::size_t knot) const {
  if (knot >= knots_.size())
    throw std::invalid_argument(knot_label(knot) + " does not exist: the curve has " +
                                std::to_string(knots_.size()) + " knots");
}

void Curve::reapply_rules_around(std::size_t knot) noexcept {
  const std::size_t lo = knot > 0 ? knot - 1 : 0;
  const std::size_t hi = std::min(knot + 1, knots_.size() - 1);
  for (std::size_t i = lo; i <= hi; ++i) apply_slope_rule(knots_, i);
}

// Runs `edit` (which changes knot `knot` in place, possibly its time) and re-applies the rules of
// the knot and its neighbours; returns the segments whose shape data actually changed. An edit of
// knot k can reach segments k - 2 (through knot k - 1's in_slope) to k + 1 (knot k + 1's out_slope).
template <class Edit>
SegmentRange Curve::edit_knot(std::size_t knot, Edit&& edit) {
  const auto k = static_cast<std::ptrdiff_t>(knot);
  const SegmentRange window = clamp_range(k - 2, k + 1, segment_count());
  std::vector<Knot> before;
  if (!window.empty())
    before.assign(knots_.begin() + static_cast<std::ptrdiff_t>(window.first),
                  knots_.begin() + static_cast<std::ptrdiff_t>(window.last) + 2);
  edit(knots_[knot]);
  times_[knot] = knots_[knot].time;
  reapply_rules_around(knot);
  if (window.empty()) return window;
  SegmentRange changed = SegmentRange::none();
  for (std::size_t s = window.first; s <= window.last; ++s) {
    const std::size_t local = s - window.first;
    if (same_shape(before[local], before[local + 1], knots_[s], knots_[s + 1])) continue;
    if (changed.empty()) changed.first = s;
    changed.last = s;
  }
  return changed;
}

SegmentRange Curve::set_value(std::size_t knot, double value) {
  check_knot_index(knot);
  require_finite(knot, "value", value);
  return edit_knot(knot, [&](Knot& k) { k.value = value; });
}

SegmentRange Curve::set_in_slope(std::size_t knot, double slope) {
  check_knot_index(knot);
  require_finite(knot, "in_slope", slope);
  return edit_knot(knot, [&](Knot& k) {
    k.rule = SlopeRule::user;
    k.in_slope = slope;
    k.broken = k.broken || k.in_slope != k.out_slope;
  });
}

SegmentRange Curve::set_out_slope(std::size_t knot, double slope) {
  check_knot_index(knot);
  require_finite(knot, "out_slope", slope);
  return edit_knot(knot, [&](Knot& k) {
    k.rule = SlopeRule::user;
    k.out_slope = slope;
    k.broken = k.broken || k.in_slope != k.out_slope;
  });
}

SegmentRange Curve::set_slopes(std::size_t knot, double in_slope, double out_slope) {
  check_knot_index(knot);
  require_finite(knot, "in_slope", in_slope);
  require_finite(knot, "out_slope", out_slope);
  return edit_knot(knot, [&](Knot& k) {
    k.rule = SlopeRule::user;
    k.in_slope = in_slope;
    k.out_slope = out_slope;
    k.broken = in_slope != out_slope;
  });
}

SegmentRange Curve::set_slope(std::size_t knot, double slope) {
  check_knot_index(knot);
  require_finite(knot, "slope", slope);
  return edit_knot(knot, [&](Knot& k) {
    k.rule = SlopeRule::user;
    k.in_slope = slope;
    k.out_slope = slope;
    k.broken = false;
  });
}

SegmentRange Curve::set_rule(std::size_t knot, SlopeRule rule) {
  check_knot_index(knot);
  require_known(knot, rule);
  return edit_knot(knot, [&](Knot& k) { k.rule = rule; });
}

SegmentRange Curve::set_interpolation(std::size_t knot, Interpolation interpolation) {
  check_knot_index(knot);
  require_known(knot, interpolation);
  return edit_knot(knot, [&](Knot& k) { k.interpolation = interpolation; });
}

SegmentRange Curve::break_slopes(std::size_t knot) {
  check_knot_index(knot);
  return edit_knot(knot, [](Knot& k) {
    k.rule = SlopeRule::user;
    k.broken = true;
  });
}

SegmentRange Curve::unify_slopes(std::size_t knot) {
  check_knot_index(knot);
  if (!knots_[knot].broken) return SegmentRange::none();
  const bool first = knot == 0;
  const bool last = knot + 1 == knots_.size();
  return edit_knot(knot, [&](Knot& k) {
    const double slope = first && !last   ? k.out_slope
                         : last && !first ? k.in_slope
                                          : 0.5 * (k.in_slope + k.out_slope);
    k.rule = SlopeRule::user;
    k.in_slope = slope;
    k.out_slope = slope;
    k.broken = false;
  });
}

std::size_t Curve::insert_knot(double t) {
  if (!std::isfinite(t))
    throw std::invalid_argument("insert_knot: time " + number_text(t) + " is not finite");
  if (!(t > start_time() && t < end_time()))
    throw std::invalid_argument("insert_knot: time " + number_text(t) +
                                " is not strictly inside the curve's times [" +
                                number_text(start_time()) + ", " + number_text(end_time()) + "]");
  const std::size_t segment = segment_at(t);
  if (times_[segment] == t)
    throw std::invalid_argument("insert_knot: " + knot_label(segment) + " is already at time " +
                                number_text(t));
  Knot& a = knots_[segment];
  Knot& b = knots_[segment + 1];
  const CurveSample split = evaluate_segment(segment, t);
  Knot inserted;
  inserted.time = t;
  inserted.value = split.value;
  inserted.in_slope = split.slope;
  inserted.out_slope = split.slope;
  inserted.rule = SlopeRule::user;
  inserted.interpolation = a.interpolation;
  // Freeze the neighbours: a rule re-applied with the new knot as neighbour would move them.
  a.rule = SlopeRule::user;
  b.rule = SlopeRule::user;
  const auto at = static_cast<std::ptrdiff_t>(segment + 1);
  knots_.insert(knots_.begin() + at, inserted);
  times_.insert(times_.begin() + at, t);
  return segment + 1;
}

SegmentRange Curve::remove_knot(std::size_t knot) {
  check_knot_index(knot);
  if (knots_.size() == 1)
    throw std::invalid_argument(knot_label(knot) + " is the only knot and cannot be removed");
  const auto k = static_cast<std::ptrdiff_t>(knot);
  knots_.erase(knots_.begin() + k);
  times_.erase(times_.begin() + k);
  // The former neighbours are now knots k - 1 and k, adjacent; their rules see new neighbours.
  if (knot > 0) apply_slope_rule(knots_, knot - 1);
  if (knot < knots_.size()) apply_slope_rule(knots_, knot);
  return clamp_range(k - 2, k, segment_count());
}

std::size_t Curve::move_knot(std::size_t knot, double new_time) {
  check_knot_index(knot);
  require_finite(knot, "new time", new_time);
  if (knot > 0 && !(new_time > times_[knot - 1]))
    throw std::invalid_argument(knot_label(knot) + ": new time " + number_text(new_time) +
                                " is not after " + knot_label(knot - 1) + "'s time " +
                                number_text(times_[knot - 1]));
  if (knot + 1 < knots_.size() && !(new_time < times_[knot + 1]))
    throw std::invalid_argument(knot_label(knot) + ": new time " + number_text(new_time) +
                                " is not before " + knot_label(knot + 1) + "'s time " +
                                number_text(times_[knot + 1]));
  edit_knot(knot, [&](Knot& k) { k.time = new_time; });
  return knot;
}

}  // namespace pace::anim
