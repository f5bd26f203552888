#pragma once
// The stroboscopic picture of `pace speed --strobe`: one image rendered through Embree with the
// path objects (and their children) placed at every N-th frame (one instance per exposure, like
// an onion skin), the rest of the scene as at the first frame, and over it each path drawn with a tick at every
// frame coloured by that frame's speed against the object's mean (as Maya's motion trails and
// Blender's motion paths do): even spacing shows as even ticks of one colour.

#include <vector>

#include "pace/image/speed_color_map.h"
#include "pace/measure/speed_samples.h"
#include "pace/pictures/plot_canvas.h"
#include "pace/scene/scene.h"

namespace pace::pictures {

// The frames of `frames` that get an exposure: the first and every `every`-th after it.
// Throws std::invalid_argument for every < 1.
std::vector<int> strobed_frames(const std::vector<int>& frames, int every);

// Renders the strobe image for `objects` (measured at the frames to tick, ascending), exposures
// at strobed_frames(frames, every), from the camera at the first frame. Throws what the renderer
// throws (std::invalid_argument for a bad scene camera, std::runtime_error for Embree failures).
Canvas render_strobe(const scene::Scene& scene, const std::vector<measure::ObjectSpeed>& objects, int every);

// The tick colour for `speed` against `mean` (pace/image/speed_color_map.h, which
// `pace render --shading speed` colours objects with too).
using image::relative_speed_color;

}  // namespace pace::pictures
