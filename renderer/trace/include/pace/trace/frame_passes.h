#pragma once
// What the passes of one frame need beyond the frame itself (pace/image/aov.h): for the motion
// pass the next frame, for Cryptomatte each instance's ID.

#include <vector>

#include "pace/world/frame_description.h"

namespace pace::trace {

struct FramePasses {
  const world::FrameDescription* next = nullptr;  // the next frame of the same scene; null: motion 0
  // Per instance of the frame being rendered, its instance in `next` (the same object), or -1
  // where the object is not drawn next frame (its motion is then 0).
  std::vector<int> next_instance;
  // Per instance, the Cryptomatte ID of its object's name (pace/image/cryptomatte.h).
  std::vector<float> object_ids;
};

}  // namespace pace::trace
