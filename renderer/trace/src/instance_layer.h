#pragma once
// The top-level Embree scene: one instance geometry per object, pointing at its prototype's BVH.
// Between frames the instance geometries are kept; only changed transforms are re-committed.

#include <cstddef>
#include <vector>

#include "embree_device.h"
#include "pace/world/frame_description.h"

namespace pace::trace {

// Throws std::invalid_argument naming instance i if its prototype index is not below
// `prototype_count`, or a transform fails is_renderable_transform() (pace/world/frame_description.h).
void validate_instances(const std::vector<world::Instance>& instances, std::size_t prototype_count);

class InstanceLayer {
 public:
  // With motion blur every instance has two time steps (transform_open at ray time 0,
  // transform_close at 1); without it one (transform_open).
  InstanceLayer(const EmbreeDevice& device, bool motion_blur);

  // Makes the top-level scene hold exactly `instances` (already validated), instance i having
  // geometry ID i and instancing scenes[instances[i].prototype] (the prototypes' scenes, and any
  // other the caller numbers after them: the still scene). Commits only what changed: moved
  // instances, and instances of the scenes that changed (`changed_scenes`, per scene; may be
  // empty). Throws std::runtime_error with Embree's message.
  void update(const std::vector<world::Instance>& instances, const std::vector<RTCScene>& scenes,
              const std::vector<bool>& changed_scenes = {});

  [[nodiscard]] RTCScene scene() const noexcept { return top_.get(); }

 private:
  void set_transforms(RTCGeometry geometry, const world::Instance& instance) const noexcept;

  const EmbreeDevice* device_;
  bool motion_blur_;
  EmbreeScene top_;
  std::vector<EmbreeGeometry> geometries_;  // geometries_[i] has ID i in top_
  std::vector<world::Instance> committed_;  // what geometries_ currently show
  bool ever_committed_ = false;
};

}  // namespace pace::trace
