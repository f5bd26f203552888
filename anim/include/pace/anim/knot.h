#pragma once
// A knot of a scalar animation curve: a value at a time, its slopes, and how they are chosen.

namespace pace::anim {

// The numbers anim accepts, checked when curves and paths are built or edited: every knot time,
// value and slope and every path coordinate and parameter within ±max_magnitude, successive knot
// times and path parameters at least min_knot_spacing apart. Then no difference, slope (Δv / h)
// or second derivative (Δv / h²) can overflow a double, and evaluation stays finite. These are
// the arithmetic's limits; scene files are held to tighter, human ones (pace/scene/scene_limits.h).
inline constexpr double max_magnitude = 1e100;
inline constexpr double min_knot_spacing = 1e-50;

// The shape of the segment that starts at a knot and ends at the next one.
enum class Interpolation { hermite, linear, step };

// How a knot's slopes are chosen. Every rule but `user` is recomputed from the neighbouring knots
// whenever a neighbour's time or value changes; `user` slopes are kept as given.
enum class SlopeRule { catmull_rom, flat, linear, monotone, user };

// What a curve does outside [start_time, end_time]: hold the end value, or continue along the end
// slope (in_slope of the first knot before it, out_slope of the last knot after it).
enum class Extrapolation { held, linear };

struct Knot {
  double time = 0;  // t, in the curve's time unit (frames for channels)
  double value = 0;
  double in_slope = 0;   // d value / d time arriving at the knot (used by the segment before it)
  double out_slope = 0;  // d value / d time leaving the knot (used by the segment after it)
  SlopeRule rule = SlopeRule::catmull_rom;
  bool broken = false;  // in_slope and out_slope are independent (the curve may have a corner here)
  Interpolation interpolation = Interpolation::hermite;  // of the segment starting at this knot
};

}  // namespace pace::anim
