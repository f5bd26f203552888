#pragma once
// The arc length of a moving point's trajectory in continuous time: the limit of inscribed polylines
// (so a jump counts as its straight distance: the total variation), for a trajectory that is smooth
// between known breakpoints.

#include <functional>
#include <span>

#include <glm/glm.hpp>

namespace pace::measure {

// Length of p(t) over [t0, t1]. `breakpoints` (sorted) are the times where p may kink or jump; p is
// right-continuous there (a jump at b shows at b) and smooth between them; t is in frames. Each
// smooth piece is cut into sub-intervals of at most a quarter frame on which the speed |p'(t)|
// (fourth-order central differences) is integrated by adaptive Gauss–Legendre quadrature to
// `relative_tolerance` of the length; a jump at b adds |p(b) − p(b⁻)|,
// b⁻ the double just before b. Zero for t1 <= t0. (Chords alone cannot see a motion that turns
// back between two samples; the speed's integral does.)
double trajectory_length(const std::function<glm::dvec3(double)>& p, double t0, double t1,
                         std::span<const double> breakpoints, double relative_tolerance = 1e-9);

}  // namespace pace::measure
