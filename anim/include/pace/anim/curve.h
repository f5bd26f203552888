#pragma once
// A scalar animation curve: sorted knots joined by Hermite, linear or step segments.
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "pace/anim/hermite.h"
#include "pace/anim/knot.h"
#include "pace/anim/segment_range.h"
#include "pace/anim/side.h"

namespace pace::anim {

struct CurveSample {
  double value;
  double slope;  // d value / d time
};

// A caller-owned lookup hint. Evaluating at increasing times with the same cursor finds the segment
// in O(1); any time is still correct, only slower (a binary search).
struct CurveCursor {
  std::size_t segment = 0;
};

class Curve {
 public:
  // Throws std::invalid_argument naming the knot ("knot 3: time 2 is not after knot 2's time 2")
  // for non-finite numbers, unsorted or duplicate times, an unknown enum value, an unbroken `user`
  // knot whose in_slope and out_slope differ, or no knot at all. One knot is a constant. Knots with
  // a rule other than `user` get their slopes (and broken flag) from the rule; the given ones are
  // ignored.
  explicit Curve(std::vector<Knot> knots, Extrapolation before = Extrapolation::held,
                 Extrapolation after = Extrapolation::held);

  // Knots at (times[i], values[i]) with one slope rule and one interpolation for all.
  // Throws std::invalid_argument if the spans differ in length, or as the constructor does.
  static Curve from_values(std::span<const double> times, std::span<const double> values,
                           SlopeRule rule = SlopeRule::catmull_rom,
                           Interpolation interpolation = Interpolation::hermite);

  // Evaluation never throws and never returns NaN: a NaN time reads as start_time(), and linear
  // extrapolation saturates at +-DBL_MAX instead of overflowing.
  double value(double t) const noexcept;
  CurveSample evaluate(double t) const noexcept;                       // O(log n)
  CurveSample evaluate(double t, CurveCursor& cursor) const noexcept;  // O(1) when t increases
  double second_derivative(double t) const noexcept;                   // d^2 value / d time^2
  // The value at t with the one-sided slope from `side`: at a knot, the limit of the segment
  // before it (left) or after it (right); at the first and last knot, the extrapolation outside.
  // Away from knots it equals evaluate(t). A step segment's value is its left or right limit too.
  CurveSample evaluate(double t, Side side) const noexcept;

  // Segment `segment`'s own polynomial (or line, or step) at t, even outside its time interval; the
  // left and right limits at a knot are evaluate_segment(i - 1, t_i) and evaluate_segment(i, t_i).
  // Requires segment < segment_count().
  CurveSample evaluate_segment(std::size_t segment, double t) const noexcept;
  double segment_second_derivative(std::size_t segment, double t) const noexcept;
  // The segment whose interval [t_i, t_{i+1}) holds t, clamped to [0, segment_count() - 1] (the
  // last segment also owns end_time()). Zero for a one-knot curve.
  std::size_t segment_at(double t) const noexcept;

  std::span<const Knot> knots() const noexcept { return knots_; }
  std::size_t size() const noexcept { return knots_.size(); }
  std::size_t segment_count() const noexcept { return knots_.size() - 1; }
  double start_time() const noexcept { return knots_.front().time; }
  double end_time() const noexcept { return knots_.back().time; }
  Extrapolation before() const noexcept { return before_; }
  Extrapolation after() const noexcept { return after_; }

  // Editing. Each validates its arguments (throwing std::invalid_argument naming the knot, before
  // changing anything) and returns the segments whose shape changed, neighbours whose slope rule
  // was re-applied included. Slopes given by hand make the knot's rule `user`.
  SegmentRange set_value(std::size_t knot, double value);
  SegmentRange set_in_slope(std::size_t knot, double slope);                     // breaks the knot if != out_slope
  SegmentRange set_out_slope(std::size_t knot, double slope);                    // breaks the knot if != in_slope
  SegmentRange set_slopes(std::size_t knot, double in_slope, double out_slope);  // broken if they differ
  SegmentRange set_slope(std::size_t knot, double slope);                        // both sides, unified
  SegmentRange set_rule(std::size_t knot, SlopeRule rule);                       // `user` keeps the current slopes
  SegmentRange set_interpolation(std::size_t knot, Interpolation interpolation);
  // In and out slopes independent from now on: the knot keeps its current slopes as `user` ones.
  // The shape does not change, so the range is empty.
  SegmentRange break_slopes(std::size_t knot);
  // C1 again, with a `user` slope: the average of in and out inside the curve; at the first knot
  // out_slope wins, at the last knot in_slope wins (the side that shapes a segment). No-op if the
  // knot is not broken.
  SegmentRange unify_slopes(std::size_t knot);
  // Adds a knot at t (start_time() < t < end_time(), no knot at t yet) by exactly splitting its
  // segment: the curve's shape does not change. The new knot and its two neighbours get `user`
  // slopes (the neighbours keep their current ones) so that no rule re-application moves them.
  // Returns the new knot's index.
  std::size_t insert_knot(double t);
  // Removes a knot (not the only one); neighbours re-apply their rules. The range is in the
  // numbering after removal.
  SegmentRange remove_knot(std::size_t knot);
  // Moves a knot in time, keeping the knot order: new_time must lie strictly between the
  // neighbours' times, otherwise std::invalid_argument (a knot never passes a neighbour). Returns
  // the knot's index, which therefore does not change.
  std::size_t move_knot(std::size_t knot, double new_time);

 private:
  CurveSample evaluate_moving_cursor(double t, CurveCursor& cursor) const noexcept;
  CurveSample extrapolate_before(double t) const noexcept;
  CurveSample extrapolate_after(double t) const noexcept;
  std::size_t segment_forward_of(std::size_t from, double t) const noexcept;
  void check_knot_index(std::size_t knot) const;
  void reapply_rules_around(std::size_t knot) noexcept;
  template <class Edit>
  SegmentRange edit_knot(std::size_t knot, Edit&& edit);

  std::vector<Knot> knots_;
  std::vector<double> times_;  // knots_[i].time, contiguous for the binary search
  Extrapolation before_;
  Extrapolation after_;
};

// Inline: the hot paths of sampling at increasing times.

inline CurveSample Curve::evaluate_segment(std::size_t segment, double t) const noexcept {
  const Knot& a = knots_[segment];
  const Knot& b = knots_[segment + 1];
  if (a.interpolation == Interpolation::linear) [[unlikely]] {
    const double s = (t - a.time) / (b.time - a.time);
    return {std::lerp(a.value, b.value, s), (b.value - a.value) / (b.time - a.time)};
  }
  if (a.interpolation == Interpolation::step) [[unlikely]]
    return {t < b.time ? a.value : b.value, 0.0};
  const HermiteSample h = hermite(t, a.time, b.time, a.value, a.out_slope, b.value, b.in_slope);
  return {h.value, h.first};
}

inline CurveSample Curve::evaluate(double t, CurveCursor& cursor) const noexcept {
  // t in the cursor's segment or the next one (never true for NaN, which takes the full path).
  // Branches rather than a branch-free step: with several samples per segment they predict well
  // and keep the cursor off the loop's critical dependency chain.
  const std::size_t i = cursor.segment;
  const std::size_t n = times_.size();
  if (i + 1 < n && times_[i] <= t) [[likely]] {
    if (t < times_[i + 1]) [[likely]]
      return evaluate_segment(i, t);
    if (i + 2 < n && t < times_[i + 2]) {
      cursor.segment = i + 1;
      return evaluate_segment(i + 1, t);
    }
  }
  return evaluate_moving_cursor(t, cursor);
}

}  // namespace pace::anim
