#pragma once
// Which scene objects are placed the same at every time: read from their channels (and their
// parents'), never from sampled frames, so that the answer — and with it how the renderer traces
// them (world::Instance::still) — is the same for every frame range, chunk and run of the scene.

#include <cstddef>
#include <vector>

#include "pace/scene/scene.h"
#include "pace/world/frame_description.h"

namespace pace::sequence {

// Per Scene::objects entry: true when its world transform cannot change with time — a fixed
// matrix or constant position, rotation and scale, under parents that are still too — and its
// mesh does not deform. A keyed channel counts as moving even if its keys are equal, and so does
// every path motion: the answer errs only towards "moving", which costs speed, never correctness.
std::vector<bool> still_objects(const scene::Scene& scene);

// Marks each instance of `frame` whose object (`instance_objects`, from scene::describe_frame) is
// still: world::Instance::still.
void mark_still_instances(world::FrameDescription& frame, const std::vector<std::size_t>& instance_objects,
                          const std::vector<bool>& still);

}  // namespace pace::sequence
