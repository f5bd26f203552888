#include "pace/anim/slopes.h"

namespace pace::anim {

double secant_slope(std::span<const Knot> knots, std::size_t segment) noexcept {
  const Knot& a = knots[segment];
  const Knot& b = knots[segment + 1];
  return (b.value - a.value) / (b.time - a.time);
}

double catmull_rom_slope(std::span<const Knot> knots, std::size_t i) noexcept {
  const std::size_t n = knots.size();
  if (n < 2) return 0.0;
  if (i == 0) return secant_slope(knots, 0);
  if (i == n - 1) return secant_slope(knots, n - 2);
  return (knots[i + 1].value - knots[i - 1].value) / (knots[i + 1].time - knots[i - 1].time);
}

double monotone_slope(std::span<const Knot> knots, std::size_t i) noexcept {
  const std::size_t n = knots.size();
  if (n < 2) return 0.0;
  if (i == 0) return secant_slope(knots, 0);
  if (i == n - 1) return secant_slope(knots, n - 2);
  const double d_before = secant_slope(knots, i - 1);
  const double d_after = secant_slope(knots, i);
  // A sign change or a flat neighbour: the knot is an extremum (or plateau edge) and must be flat.
  if (!(d_before * d_after > 0.0)) return 0.0;
  const double h_before = knots[i].time - knots[i - 1].time;
  const double h_after = knots[i + 1].time - knots[i].time;
  // Fritsch-Butland weights for uneven spacing (as in PCHIP): each ratio m / d stays <= 3.
  const double w_before = 2.0 * h_after + h_before;
  const double w_after = h_after + 2.0 * h_before;
  return (w_before + w_after) / (w_before / d_before + w_after / d_after);
}

KnotSlopes linear_slopes(std::span<const Knot> knots, std::size_t i) noexcept {
  const std::size_t n = knots.size();
  if (n < 2) return {0.0, 0.0};
  const double in = i > 0 ? secant_slope(knots, i - 1) : secant_slope(knots, 0);
  const double out = i + 1 < n ? secant_slope(knots, i) : secant_slope(knots, n - 2);
  return {in, out};
}

KnotSlopes slopes_from_rule(std::span<const Knot> knots, std::size_t i) noexcept {
  switch (knots[i].rule) {
    case SlopeRule::catmull_rom: {
      const double m = catmull_rom_slope(knots, i);
      return {m, m};
    }
    case SlopeRule::flat: return {0.0, 0.0};
    case SlopeRule::linear: return linear_slopes(knots, i);
    case SlopeRule::monotone: {
      const double m = monotone_slope(knots, i);
      return {m, m};
    }
    case SlopeRule::user: break;
  }
  return {knots[i].in_slope, knots[i].out_slope};
}

void apply_slope_rule(std::span<Knot> knots, std::size_t i) noexcept {
  Knot& knot = knots[i];
  if (knot.rule == SlopeRule::user) return;
  const KnotSlopes slopes = slopes_from_rule(knots, i);
  knot.in_slope = slopes.in_slope;
  knot.out_slope = slopes.out_slope;
  knot.broken = knot.rule == SlopeRule::linear;
}

}  // namespace pace::anim
