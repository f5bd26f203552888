#pragma once
// Positions sampled elsewhere (a Blender object's matrix_world per frame, say) measured as `pace
// speed` measures a glTF node: steps are the chords between successive listed frames, through the
// one step loop of pace_measure, and summarised the same way (cv: population standard deviation
// of the steps' speeds over their mean).

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "pace/measure/speed_samples.h"

namespace pace::measure {

// frames strictly increasing whole frames, one world position (scene units) each; fps gives each
// sample's time in seconds from the first frame. s is the polyline's length up to each frame.
// Throws base::InputError naming the first bad frame or position (not increasing; a coordinate
// not finite or beyond anim::max_magnitude; counts that differ, none at all) or a frame rate that is not positive.
ObjectSpeed measure_positions(const std::vector<int>& frames, const std::vector<glm::dvec3>& positions, double fps,
                              std::string name = "positions");

}  // namespace pace::measure
