#pragma once
// A scalar cubic B-spline on a clamped uniform knot vector: C2, approximating its control values
// except at the two ends, which it interpolates.
#include <cstddef>
#include <span>
#include <vector>

#include "pace/anim/segment_range.h"

namespace pace::anim {

struct BSplineSample {
  double value;
  double first;   // d value / d u
  double second;  // d^2 value / d u^2
};

class BSpline {
 public:
  // n >= 4 finite control values; u runs over [0, n - 3], one segment per unit of u. The knot
  // vector is 0,0,0,0,1,2,...,n-4,n-3,n-3,n-3,n-3. Throws std::invalid_argument naming the control
  // value that is not finite, or the count if it is below 4.
  explicit BSpline(std::vector<double> control_values);

  std::span<const double> control_values() const noexcept { return control_; }
  std::size_t control_count() const noexcept { return control_.size(); }
  std::size_t segment_count() const noexcept { return control_.size() - 3; }
  double u_end() const noexcept { return static_cast<double>(segment_count()); }
  // Knot j of the clamped knot vector, j in [0, control_count() + 3].
  double knot(std::size_t j) const noexcept;
  // The segment whose interval [i, i + 1) holds u, clamped to [0, segment_count() - 1].
  std::size_t segment_at(double u) const noexcept;

  // u is clamped to [0, u_end()] (NaN reads as 0); derivatives at the ends are one-sided. Exact
  // derivatives from the derivative splines (degree 2 and 1), evaluated with de Boor's algorithm.
  BSplineSample evaluate(double u) const noexcept;
  // Segment `segment`'s own polynomial at any u (no clamping): the one-sided limits at a knot.
  // Requires segment < segment_count().
  BSplineSample evaluate_segment(std::size_t segment, double u) const noexcept;

  // Changes one control value; returns the segments it influences, [i - 3, i] clamped.
  SegmentRange set_control_value(std::size_t i, double value);
  static SegmentRange segments_influenced_by(std::size_t control, std::size_t control_count) noexcept;

 private:
  void update_derivative_controls(std::size_t first_changed, std::size_t last_changed) noexcept;

  std::vector<double> control_;  // P_i, i in [0, n)
  std::vector<double> first_;    // Q_i = 3 (P_{i+1} - P_i) / (u_{i+4} - u_{i+1}), i in [0, n-1)
  std::vector<double> second_;   // R_i = 2 (Q_{i+1} - Q_i) / (u_{i+4} - u_{i+2}), i in [0, n-2)
};

}  // namespace pace::anim
