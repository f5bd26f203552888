#include "embree_top_level.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <embree3/rtcore.h>

namespace pace::bench {

struct EmbreeTopLevel::Impl {
  RTCDevice device = nullptr;
  RTCScene mesh = nullptr;
  RTCScene top = nullptr;
  std::vector<RTCGeometry> instances;
  int side = 1;  // instances per grid row

  ~Impl() {
    for (RTCGeometry instance : instances) rtcReleaseGeometry(instance);
    if (top != nullptr) rtcReleaseScene(top);
    if (mesh != nullptr) rtcReleaseScene(mesh);
    if (device != nullptr) rtcReleaseDevice(device);
  }
};

EmbreeTopLevel::EmbreeTopLevel(int count) : impl_(std::make_unique<Impl>()) {
  if (count < 1) throw std::runtime_error("top level: at least one instance");
  impl_->device = rtcNewDevice(nullptr);
  if (impl_->device == nullptr) throw std::runtime_error("top level: rtcNewDevice failed");
  // One triangle: the top-level build sees only each instance's bounds.
  impl_->mesh = rtcNewScene(impl_->device);
  RTCGeometry triangle = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* positions = static_cast<float*>(
      rtcSetNewGeometryBuffer(triangle, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(triangle, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), 1));
  if (positions == nullptr || indices == nullptr) throw std::runtime_error("top level: buffer allocation failed");
  const float corners[9] = {-0.1f, -0.1f, 0, 0.1f, -0.1f, 0, 0, 0.1f, 0};
  for (int i = 0; i < 9; ++i) positions[i] = corners[i];
  for (unsigned i = 0; i < 3; ++i) indices[i] = i;
  rtcCommitGeometry(triangle);
  rtcAttachGeometry(impl_->mesh, triangle);
  rtcReleaseGeometry(triangle);
  rtcCommitScene(impl_->mesh);

  impl_->top = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->top, RTC_SCENE_FLAG_ROBUST);            // as pace's top-level scene
  rtcSetSceneBuildQuality(impl_->top, RTC_BUILD_QUALITY_MEDIUM);  // as pace's top-level scene
  impl_->side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  for (int i = 0; i < count; ++i) {
    RTCGeometry instance = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(instance, impl_->mesh);
    rtcAttachGeometryByID(impl_->top, instance, static_cast<unsigned>(i));
    impl_->instances.push_back(instance);
  }
  move_to(0);
  if (rtcGetDeviceError(impl_->device) != RTC_ERROR_NONE) throw std::runtime_error("top level: BVH build failed");
}

EmbreeTopLevel::~EmbreeTopLevel() = default;

void EmbreeTopLevel::move_to(int frame) {
  const int count = static_cast<int>(impl_->instances.size());
  const float spacing = 40.0f / static_cast<float>(impl_->side);
  for (int i = 0; i < count; ++i) {
    const float angle = 0.13f * static_cast<float>(frame) + 0.7f * static_cast<float>(i);
    const float c = std::cos(angle), s = std::sin(angle);
    const float x = -20 + spacing * static_cast<float>(i % impl_->side) + 0.3f * spacing * c;
    const float z = -20 + spacing * static_cast<float>(i / impl_->side) + 0.3f * spacing * s;
    const float transform[12] = {c, 0, -s, 0, 1, 0, s, 0, c, x, 0, z};  // a turn about y, then placed
    rtcSetGeometryTransform(impl_->instances[static_cast<std::size_t>(i)], 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR,
                            transform);
    rtcCommitGeometry(impl_->instances[static_cast<std::size_t>(i)]);
  }
  rtcCommitScene(impl_->top);
}

}  // namespace pace::bench
