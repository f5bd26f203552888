#pragma once
// Slope rules: the slopes a knot gets from its neighbours. Every rule reads only knots i - 1, i and
// i + 1, so an edit of one knot changes the slopes of at most three knots.
#include <cstddef>
#include <span>

#include "pace/anim/knot.h"

namespace pace::anim {

struct KnotSlopes {
  double in_slope;
  double out_slope;
};

// The secant (v_{i+1} - v_i) / (t_{i+1} - t_i) of segment i. Requires i + 1 < knots.size().
double secant_slope(std::span<const Knot> knots, std::size_t segment) noexcept;

// Catmull-Rom: (v_{i+1} - v_{i-1}) / (t_{i+1} - t_{i-1}) inside; the one-sided secant at the ends.
double catmull_rom_slope(std::span<const Knot> knots, std::size_t i) noexcept;

// Monotone (Fritsch-Carlson family): zero at a local extremum or beside a flat segment, otherwise
// the Fritsch-Butland weighted harmonic mean of the two secants, which keeps the slope ratios
// alpha = m_i / d, beta = m_{i+1} / d within [0, 3] on every segment, inside the Fritsch-Carlson
// monotonicity region. Ends use the one-sided secant. The curve never overshoots its knot values.
double monotone_slope(std::span<const Knot> knots, std::size_t i) noexcept;

// Linear: in_slope from the previous knot, out_slope towards the next (a corner in general). At an
// end, the missing side copies the other.
KnotSlopes linear_slopes(std::span<const Knot> knots, std::size_t i) noexcept;

// The slopes knot i's rule gives it; for SlopeRule::user, its current slopes. One knot: zero.
KnotSlopes slopes_from_rule(std::span<const Knot> knots, std::size_t i) noexcept;

// Sets knot i's slopes (and broken flag: only `linear` breaks a knot) from its rule; leaves a
// `user` knot as it is.
void apply_slope_rule(std::span<Knot> knots, std::size_t i) noexcept;

}  // namespace pace::anim
