#include "direct_layer.h"

namespace pace::trace {

DirectLayer::DirectLayer(const EmbreeDevice& device) : device_(&device) {}

bool DirectLayer::applies(const std::vector<world::Instance>& instances,
                          const std::vector<world::Prototype>& prototypes, bool motion_blur) noexcept {
  if (motion_blur || instances.empty()) return false;
  std::vector<bool> used(prototypes.size(), false);
  const glm::dmat4 identity(1.0);
  for (const world::Instance& instance : instances) {
    if (instance.transform_open != identity || instance.transform_close != identity) return false;
    if (prototypes[instance.prototype].deforming || used[instance.prototype]) return false;
    used[instance.prototype] = true;
  }
  return true;
}

RTCScene DirectLayer::update(const std::vector<world::Instance>& instances,
                             const std::vector<EmbreeScene>& prototype_scenes) {
  // One instance: its prototype's scene holds its geometry as ID 0 already.
  if (instances.size() == 1) return prototype_scenes[instances.front().prototype].get();
  std::vector<std::uint32_t> wanted;
  wanted.reserve(instances.size());
  for (const world::Instance& instance : instances) wanted.push_back(instance.prototype);
  if (scene_ && wanted == attached_) return scene_.get();

  // The prototypes' scene settings, so the BVH is built as theirs are.
  scene_ = device_->new_scene();
  rtcSetSceneFlags(scene_.get(), RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_.get(), RTC_BUILD_QUALITY_HIGH);
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    // A geometry may be in several scenes: the prototype's and this one share it.
    rtcAttachGeometryByID(scene_.get(), rtcGetGeometry(prototype_scenes[wanted[i]].get(), 0), static_cast<unsigned>(i));
  }
  rtcCommitScene(scene_.get());
  attached_ = std::move(wanted);
  device_->check("building the scene of untransformed instances");
  return scene_.get();
}

}  // namespace pace::trace
