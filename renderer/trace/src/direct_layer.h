#pragma once
// Frames traced without an instance level. When every instance of a frame sits untransformed (the
// identity, at both ends of the shutter) and is rigid, rays need no instance transform: the
// prototypes' own geometries are traced directly, in one scene whose geometry i is instance i's
// prototype geometry (a frame with one instance traces its prototype's own scene, so nothing is
// built). The same triangles, the same ray arithmetic (an identity transform changes no bit of a
// ray), the same hits; only the instance traversal step is gone (bench/user_render_benchmark.sh).

#include <cstdint>
#include <vector>

#include "embree_device.h"
#include "pace/world/frame_description.h"

namespace pace::trace {

class DirectLayer {
 public:
  explicit DirectLayer(const EmbreeDevice& device);

  // Whether `instances` (validated) may be traced directly: no motion blur, at most one instance
  // per prototype, each untransformed and of a prototype that does not deform.
  [[nodiscard]] static bool applies(const std::vector<world::Instance>& instances,
                                    const std::vector<world::Prototype>& prototypes, bool motion_blur) noexcept;

  // The scene for `instances` (for which applies() holds): hit geometry ID g is instance g.
  // Built the first time and again only when the instances' prototypes change. Throws
  // std::runtime_error with Embree's message.
  RTCScene update(const std::vector<world::Instance>& instances, const std::vector<EmbreeScene>& prototype_scenes);

 private:
  const EmbreeDevice* device_;
  EmbreeScene scene_;                    // for two instances or more
  std::vector<std::uint32_t> attached_;  // prototype of each geometry ID in scene_
};

}  // namespace pace::trace
