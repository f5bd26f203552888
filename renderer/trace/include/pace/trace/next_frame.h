#pragma once
// The frame after the one being rendered, for the motion pass: where each surface point goes.

#include <vector>

#include "pace/world/frame_description.h"

namespace pace::trace {

struct NextFrame {
  const world::FrameDescription* frame = nullptr;  // the next frame of the same scene; null: no motion
  // Per instance of the frame being rendered, its instance in `frame` (the same object), or -1
  // where the object is not drawn next frame (its motion is then 0).
  std::vector<int> instance;
};

}  // namespace pace::trace
