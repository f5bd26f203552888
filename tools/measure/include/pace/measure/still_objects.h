#pragma once
// Objects that barely move. A joint whose path is a few micrometres long has steps that are all
// rounding noise: their coefficient of variation means nothing (a 23-joint fox showed cv 4.47 for
// a joint with path length 0.000). Such an object is *still*: its path is shorter than
// still_length_fraction of the scene's extent, and pace speed, --check-uniform and the review page
// say "still" instead of a cv.

#include <vector>

#include "pace/measure/speed_samples.h"
#include "pace/scene/scene.h"

namespace pace::measure {

// A path shorter than this fraction of the scene's extent is still.
inline constexpr double still_length_fraction = 1e-6;

// The diagonal of the bounding box of every object's origin (its world transform applied to the
// point 0) at `frames`, scene units; 0 for a scene without objects or frames.
double scene_extent(const scene::Scene& scene, const std::vector<int>& frames);

// True when a path of `length` is still in a scene of `extent` (a zero length always is).
[[nodiscard]] bool is_still(double length, double extent) noexcept;

// Marks each still object's summary (still = true, cv and deviations 0: no unevenness to report).
void mark_still_objects(std::vector<ObjectSpeed>& objects, double extent) noexcept;

}  // namespace pace::measure
