#include "instance_layer.h"

#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

namespace pace::trace {

namespace {

// Embree's column-major 3x4 layout: the linear part's columns, then the translation.
void to_float3x4(const glm::dmat4& m, float out[12]) noexcept {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 3; ++r) out[3 * c + r] = static_cast<float>(m[c][r]);
  }
}

bool same_placement(const world::Instance& a, const world::Instance& b) noexcept {
  return a.prototype == b.prototype && a.transform_open == b.transform_open && a.transform_close == b.transform_close;
}

}  // namespace

void validate_instances(const std::vector<world::Instance>& instances, std::size_t prototype_count) {
  for (std::size_t i = 0; i < instances.size(); ++i) {
    const world::Instance& instance = instances[i];
    if (instance.prototype >= prototype_count) {
      throw std::invalid_argument(fmt::format("instance {}: prototype {} does not exist (there are {})", i,
                                              instance.prototype, prototype_count));
    }
    if (!world::is_renderable_transform(instance.transform_open)) {
      throw std::invalid_argument(fmt::format("instance {}: transform_open is not finite, too large or singular", i));
    }
    if (!world::is_renderable_transform(instance.transform_close)) {
      throw std::invalid_argument(fmt::format("instance {}: transform_close is not finite, too large or singular", i));
    }
  }
}

InstanceLayer::InstanceLayer(const EmbreeDevice& device, bool motion_blur)
    : device_(&device), motion_blur_(motion_blur), top_(device.new_scene()) {
  rtcSetSceneFlags(top_.get(), RTC_SCENE_FLAG_ROBUST);
  // Rebuilt whenever an object moves, which is every frame of an animation. Medium quality builds
  // faster than low here (Embree 3.13's Morton builder is the slower one for instances: 19 against
  // 37-43 ms a frame for 10,000 moving instances, 0.6-0.8 against 1.7-2.5 ms for 1,000,
  // bench/frame_benchmark) and traces a little faster. A top level that refits instead costs more
  // trace than it saves, at 1,000 moving objects and at 10,000 (bench/top_level_benchmark).
  rtcSetSceneBuildQuality(top_.get(), RTC_BUILD_QUALITY_MEDIUM);
  device_->check("configuring the top-level scene");
}

void InstanceLayer::set_transforms(RTCGeometry geometry, const world::Instance& instance) const noexcept {
  float open[12];
  to_float3x4(instance.transform_open, open);
  rtcSetGeometryTransform(geometry, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, open);
  if (motion_blur_) {
    float close[12];
    to_float3x4(instance.transform_close, close);
    rtcSetGeometryTransform(geometry, 1, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, close);
  }
}

void InstanceLayer::update(const std::vector<world::Instance>& instances, const std::vector<RTCScene>& scenes,
                           const std::vector<bool>& changed_scenes) {
  bool changed = !ever_committed_;
  // Objects that went away.
  while (geometries_.size() > instances.size()) {
    rtcDetachGeometry(top_.get(), static_cast<unsigned>(geometries_.size() - 1));
    geometries_.pop_back();
    committed_.pop_back();
    changed = true;
  }
  for (std::size_t i = 0; i < instances.size(); ++i) {
    const world::Instance& instance = instances[i];
    const bool refitted = instance.prototype < changed_scenes.size() && changed_scenes[instance.prototype];
    if (i < geometries_.size() && same_placement(committed_[i], instance) && !refitted) continue;
    changed = true;
    const bool is_new = i >= geometries_.size();
    if (is_new) {
      EmbreeGeometry geometry = device_->new_geometry(RTC_GEOMETRY_TYPE_INSTANCE);
      if (motion_blur_) rtcSetGeometryTimeStepCount(geometry.get(), 2);
      rtcAttachGeometryByID(top_.get(), geometry.get(), static_cast<unsigned>(i));
      geometries_.push_back(std::move(geometry));
      committed_.push_back(instance);
    }
    RTCGeometry geometry = geometries_[i].get();
    // A changed scene may be a new one (the still scene, built again).
    if (is_new || committed_[i].prototype != instance.prototype || refitted) {
      rtcSetGeometryInstancedScene(geometry, scenes[instance.prototype]);
    }
    set_transforms(geometry, instance);
    rtcCommitGeometry(geometry);
    committed_[i] = instance;
  }
  if (changed) {
    rtcCommitScene(top_.get());
    ever_committed_ = true;
  }
  device_->check("updating the instances");
}

}  // namespace pace::trace
