#pragma once
// The arc-length table bound to a Path: measure it, re-measure the segments an edit changed, and
// polish a table lookup with a Newton step on the path itself.

#include <vector>

#include "pace/anim/arc_length.h"
#include "pace/anim/path.h"
#include "pace/anim/segment_range.h"

namespace pace::anim {

// position / derivative of the path, referring to it: use while the path is alive and unchanged.
MeasuredCurve measured_curve(const Path& path);
// u at every segment boundary: segment_start(0), ..., segment_end(n − 1).
std::vector<double> segment_boundaries(const Path& path);

ArcLengthTable measure_arc_length(const Path& path, ArcLengthOptions options = {});
// After path.set_point(...) returned `changed`: re-measures those segments only (no-op if empty).
void remeasure_arc_length(ArcLengthTable& table, const Path& path, SegmentRange changed);

// One Newton step on s(u) = s_node + ∫ |x'| (5-point Gauss–Legendre from the table node below u),
// improving the table's u for distance s. 6 derivative evaluations. Never throws or returns NaN.
double polish_parameter(const ArcLengthTable& table, const Path& path, double s, double u) noexcept;

}  // namespace pace::anim
