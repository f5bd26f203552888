// Curve editing: every edit validates first, re-applies the slope rules its change reaches, and
// reports the segments whose shape changed.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "knot_checks.h"
#include "number_text.h"
#include "pace/anim/curve.h"
#include "pace/anim/slopes.h"

namespace pace::anim {
namespace {

using detail::knot_label;
using detail::number_text;
using detail::require_known;
using detail::require_representable;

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

void Curve::check_knot_index(std::size_t knot) const {
  if (knot >= knots_.size())
    throw std::invalid_argument(knot_label(knot) + " does not exist: the curve has " + std::to_string(knots_.size()) +
                                " knots");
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
  require_representable(knot, "value", value);
  return edit_knot(knot, [&](Knot& k) { k.value = value; });
}

SegmentRange Curve::set_in_slope(std::size_t knot, double slope) {
  check_knot_index(knot);
  require_representable(knot, "in_slope", slope);
  return edit_knot(knot, [&](Knot& k) {
    k.rule = SlopeRule::user;
    k.in_slope = slope;
    k.broken = k.broken || k.in_slope != k.out_slope;
  });
}

SegmentRange Curve::set_out_slope(std::size_t knot, double slope) {
  check_knot_index(knot);
  require_representable(knot, "out_slope", slope);
  return edit_knot(knot, [&](Knot& k) {
    k.rule = SlopeRule::user;
    k.out_slope = slope;
    k.broken = k.broken || k.in_slope != k.out_slope;
  });
}

SegmentRange Curve::set_slopes(std::size_t knot, double in_slope, double out_slope) {
  check_knot_index(knot);
  require_representable(knot, "in_slope", in_slope);
  require_representable(knot, "out_slope", out_slope);
  return edit_knot(knot, [&](Knot& k) {
    k.rule = SlopeRule::user;
    k.in_slope = in_slope;
    k.out_slope = out_slope;
    k.broken = in_slope != out_slope;
  });
}

SegmentRange Curve::set_slope(std::size_t knot, double slope) {
  check_knot_index(knot);
  require_representable(knot, "slope", slope);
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
    const double slope = first && !last ? k.out_slope : last && !first ? k.in_slope : 0.5 * (k.in_slope + k.out_slope);
    k.rule = SlopeRule::user;
    k.in_slope = slope;
    k.out_slope = slope;
    k.broken = false;
  });
}

std::size_t Curve::insert_knot(double t) {
  if (!std::isfinite(t)) throw std::invalid_argument("insert_knot: time " + number_text(t) + " is not finite");
  if (!(t > start_time() && t < end_time()))
    throw std::invalid_argument("insert_knot: time " + number_text(t) + " is not strictly inside the curve's times [" +
                                number_text(start_time()) + ", " + number_text(end_time()) + "]");
  const std::size_t segment = segment_at(t);
  if (times_[segment] == t)
    throw std::invalid_argument("insert_knot: " + knot_label(segment) + " is already at time " + number_text(t));
  detail::require_spacing(segment + 1, times_[segment], t);
  detail::require_spacing(segment + 2, t, times_[segment + 1]);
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
  if (knots_.size() == 1) throw std::invalid_argument(knot_label(knot) + " is the only knot and cannot be removed");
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
  require_representable(knot, "new time", new_time);
  if (knot > 0 && !(new_time > times_[knot - 1]))
    throw std::invalid_argument(knot_label(knot) + ": new time " + number_text(new_time) + " is not after " +
                                knot_label(knot - 1) + "'s time " + number_text(times_[knot - 1]));
  if (knot + 1 < knots_.size() && !(new_time < times_[knot + 1]))
    throw std::invalid_argument(knot_label(knot) + ": new time " + number_text(new_time) + " is not before " +
                                knot_label(knot + 1) + "'s time " + number_text(times_[knot + 1]));
  if (knot > 0) detail::require_spacing(knot, times_[knot - 1], new_time);
  if (knot + 1 < knots_.size()) detail::require_spacing(knot + 1, new_time, times_[knot + 1]);
  edit_knot(knot, [&](Knot& k) { k.time = new_time; });
  return knot;
}

}  // namespace pace::anim
