#include "pace/anim/bspline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "number_text.h"
#include "pace/anim/knot.h"

namespace pace::anim {
namespace {

constexpr std::size_t degree = 3;

// Clamped uniform knot u_j for a spline with `count` control values.
double clamped_knot(std::size_t j, std::size_t count) noexcept {
  const double interior = static_cast<double>(j) - static_cast<double>(degree);
  return std::clamp(interior, 0.0, static_cast<double>(count - degree));
}

// de Boor's algorithm for a spline of degree p whose knot vector is the clamped one shifted by
// `shift` (derivative splines drop leading knots): knot j of this spline is u_{j + shift}. `span`
// is the index k of this spline's knot vector with knot_k <= u < knot_{k+1}; control values
// c[k - p .. k] are used. Any u is allowed: outside the span it extends the span's polynomial.
double de_boor(std::size_t p, std::size_t shift, std::span<const double> c, std::size_t span, double u,
               std::size_t count) noexcept {
  std::array<double, degree + 1> d{};
  for (std::size_t i = 0; i <= p; ++i) d[i] = c[span - p + i];
  const auto knot = [&](std::size_t j) noexcept { return clamped_knot(j + shift, count); };
  for (std::size_t r = 1; r <= p; ++r) {
    for (std::size_t i = p; i >= r; --i) {
      const double left = knot(span - p + i);
      const double right = knot(span + 1 + i - r);
      const double alpha = (u - left) / (right - left);
      d[i] = (1.0 - alpha) * d[i - 1] + alpha * d[i];
    }
  }
  return d[p];
}

// Finite and within ±max_magnitude (pace/anim/knot.h), as every curve's numbers.
void require_control_value(std::size_t i, double value) {
  const std::string label = "control value " + std::to_string(i) + ": " + detail::number_text(value);
  if (!std::isfinite(value)) throw std::invalid_argument(label + " is not finite");
  if (std::abs(value) > max_magnitude)
    throw std::invalid_argument(label + " is beyond ±" + detail::number_text(max_magnitude));
}

}  // namespace

BSpline::BSpline(std::vector<double> control_values) : control_(std::move(control_values)) {
  if (control_.size() < degree + 1)
    throw std::invalid_argument("a cubic B-spline needs at least 4 control values, got " +
                                std::to_string(control_.size()));
  for (std::size_t i = 0; i < control_.size(); ++i) require_control_value(i, control_[i]);
  first_.resize(control_.size() - 1);
  second_.resize(control_.size() - 2);
  update_derivative_controls(0, control_.size() - 1);
}

void BSpline::update_derivative_controls(std::size_t first_changed, std::size_t last_changed) noexcept {
  const std::size_t n = control_.size();
  // Q_i uses P_i and P_{i+1}; R_i uses Q_i and Q_{i+1}.
  const std::size_t q_lo = first_changed > 0 ? first_changed - 1 : 0;
  const std::size_t q_hi = std::min(last_changed, n - 2);
  for (std::size_t i = q_lo; i <= q_hi; ++i)
    first_[i] = 3.0 * (control_[i + 1] - control_[i]) / (knot(i + 4) - knot(i + 1));
  const std::size_t r_lo = q_lo > 0 ? q_lo - 1 : 0;
  const std::size_t r_hi = std::min(q_hi, n - 3);
  for (std::size_t i = r_lo; i <= r_hi; ++i)
    second_[i] = 2.0 * (first_[i + 1] - first_[i]) / (knot(i + 4) - knot(i + 2));
}

double BSpline::knot(std::size_t j) const noexcept { return clamped_knot(j, control_.size()); }

std::size_t BSpline::segment_at(double u) const noexcept {
  if (!(u > 0.0)) return 0;  // also NaN
  const double last = static_cast<double>(segment_count() - 1);
  return static_cast<std::size_t>(std::min(std::floor(u), last));
}

BSplineSample BSpline::evaluate_segment(std::size_t segment, double u) const noexcept {
  const std::size_t n = control_.size();
  const std::size_t span = segment + degree;  // u_span <= u < u_{span+1} in the cubic's knots
  // The derivative splines' knot vectors drop one (and two) leading knots, so the same interval
  // is span - 1 (and span - 2) in their numbering.
  return {de_boor(3, 0, control_, span, u, n),    //
          de_boor(2, 1, first_, span - 1, u, n),  //
          de_boor(1, 2, second_, span - 2, u, n)};
}

BSplineSample BSpline::evaluate(double u) const noexcept {
  if (std::isnan(u)) u = 0.0;
  u = std::clamp(u, 0.0, u_end());
  return evaluate_segment(segment_at(u), u);
}

SegmentRange BSpline::segments_influenced_by(std::size_t control, std::size_t control_count) noexcept {
  // Basis function N_i is non-zero on [u_i, u_{i+4}): spans i .. i + 3, segments i - 3 .. i.
  if (control >= control_count || control_count < degree + 1) return SegmentRange::none();
  const std::size_t first = control >= degree ? control - degree : 0;
  const std::size_t last = std::min(control, control_count - degree - 1);
  return {first, last};
}

SegmentRange BSpline::set_control_value(std::size_t i, double value) {
  if (i >= control_.size())
    throw std::invalid_argument("control value " + std::to_string(i) + " does not exist: the spline has " +
                                std::to_string(control_.size()));
  require_control_value(i, value);
  control_[i] = value;
  update_derivative_controls(i, i);
  return segments_influenced_by(i, control_.size());
}

}  // namespace pace::anim
