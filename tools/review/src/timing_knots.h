#pragma once
// The distance-time knots that reproduce a path object's timing, for the editor to show and drag:
// a distance-time timing's own knots (as fractions of the length), any other kind the fewest knots
// (its two ends, then one more where the error is largest, at whole frames where they can be)
// whose monotone interpolation stays within knot_tolerance of the timing's s(t)/L.

#include <functional>
#include <vector>

#include "pace/anim/distance_timing.h"
#include "pace/anim/position_motion.h"

namespace pace::review {

// The largest |fraction error| a conversion leaves, checked at knot_checks_per_frame points a frame.
inline constexpr double knot_tolerance = 9e-4;
inline constexpr int knot_checks_per_frame = 8;
// At most this many knots are made (a timing needing more keeps the last set).
inline constexpr int max_converted_knots = 64;

// Knots [frame, fraction of length] over `interval` (frames), ascending in frame.
std::vector<anim::DistanceKnot> timing_knots(const anim::PositionMotion& motion, anim::FrameInterval interval);

// The same conversion for any fraction of time (a glTF node's, measured at whole frames and
// interpolated linearly between them).
std::vector<anim::DistanceKnot> knots_reproducing(const std::function<double(double)>& fraction,
                                                  anim::FrameInterval interval);

}  // namespace pace::review
