#pragma once
// `pace render --shading speed`: each object pace speed measures drawn in the colour of its speed
// at that frame against its own mean (pace/image/speed_color_map.h), the rest grey, a legend in
// the corner. The speeds come from pace_measure (measure_speeds, as `pace speed` reports them);
// the sequence pipeline only draws the colours (sequence::ObjectColors); `pace render` binds the
// option (the words it takes: pace/sequence/shading_mode.h).

#include <string>
#include <vector>

#include "pace/scene/scene.h"
#include "pace/sequence/object_colors.h"

namespace pace::pictures {

// The grey, sRGB, of everything pace speed does not measure (and of still objects).
inline constexpr float speed_shading_grey = 0.5f;

// Per frame of `frames`, every object's linear colour; and the legend for a width x height frame.
// Throws base::InputError when the scene has nothing pace speed measures.
sequence::ObjectColors speed_colors(const scene::Scene& scene, const std::vector<int>& frames, int width, int height);

}  // namespace pace::pictures
