#pragma once
// A per-object colour override of a sequence (`pace render --shading speed`): the colours come from
// whoever asks (pace_pictures' speed shading measures speeds with pace_measure); the pipeline only
// places them on each frame's instances (world::FrameDescription::flat_colors, drawn unlit) and puts the legend over
// every frame.

#include <map>
#include <vector>

#include <glm/glm.hpp>

#include "pace/image/image.h"

namespace pace::sequence {

struct ObjectColors {
  // Per frame number: one linear RGB colour per scene object (index into Scene::objects).
  std::map<int, std::vector<glm::vec3>> by_frame;
  // Put over every frame with its top-left corner at (legend_x, legend_y), pixels: linear RGB,
  // A its coverage; empty (0 x 0): none.
  image::Image legend;
  int legend_x = 0;
  int legend_y = 0;

  [[nodiscard]] bool empty() const noexcept { return by_frame.empty(); }
};

}  // namespace pace::sequence
