#include "embree_ceiling.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include "pace/world/look_at.h"

namespace pace::bench {
namespace {

constexpr int tile_side = 16;
constexpr int packet_side = 4;
constexpr int packet_size = packet_side * packet_side;

// Direction of pixel (x, y)'s centre = corner + (x + 0.5) * step_x + (y + 0.5) * step_y, unnormalised:
// Embree does not need unit directions.
struct FloatCamera {
  float origin[3];
  float corner[3];
  float step_x[3];
  float step_y[3];
};

FloatCamera float_camera(const world::CameraPose& pose, int width, int height) {
  const world::LookAtBasis basis = world::look_at_basis(pose.position, pose.look_at, pose.up);
  const glm::dvec3 forward = basis.forward, right = basis.right, up = basis.up;
  const double half_height = std::tan(0.5 * pose.fov_y_degrees * 3.14159265358979323846 / 180.0);
  const double half_width = half_height * width / height;
  const glm::dvec3 corner = forward - half_width * right + half_height * up;
  const glm::dvec3 step_x = (2.0 * half_width / width) * right;
  const glm::dvec3 step_y = (-2.0 * half_height / height) * up;
  FloatCamera camera{};
  for (int c = 0; c < 3; ++c) {
    camera.origin[c] = static_cast<float>(pose.position[c]);
    camera.corner[c] = static_cast<float>(corner[c]);
    camera.step_x[c] = static_cast<float>(step_x[c]);
    camera.step_y[c] = static_cast<float>(step_y[c]);
  }
  return camera;
}

}  // namespace

struct EmbreeCeiling::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  RTCScene top = nullptr;  // instanced: the scene traced
  ~Impl() {
    if (top != nullptr) rtcReleaseScene(top);
    if (scene != nullptr) rtcReleaseScene(scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }
};

EmbreeCeiling::EmbreeCeiling(const world::TriangleMesh& mesh, bool instanced) : impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice(nullptr);
  if (impl_->device == nullptr) throw std::runtime_error("ceiling: rtcNewDevice failed");
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);  // as pace's prototype scenes
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* positions = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                3 * sizeof(float), mesh.positions.size()));
  auto* indices = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), mesh.indices.size() / 3));
  if (positions == nullptr || indices == nullptr) throw std::runtime_error("ceiling: buffer allocation failed");
  std::memcpy(positions, mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
  std::memcpy(indices, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t));
  rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_HIGH);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(impl_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl_->scene);
  if (instanced) {
    impl_->top = rtcNewScene(impl_->device);
    rtcSetSceneFlags(impl_->top, RTC_SCENE_FLAG_ROBUST);  // as pace's top-level scene
    rtcSetSceneBuildQuality(impl_->top, RTC_BUILD_QUALITY_MEDIUM);
    RTCGeometry instance = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(instance, impl_->scene);
    const float identity[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
    rtcSetGeometryTransform(instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, identity);
    rtcCommitGeometry(instance);
    rtcAttachGeometry(impl_->top, instance);
    rtcReleaseGeometry(instance);
    rtcCommitScene(impl_->top);
  }
  if (rtcGetDeviceError(impl_->device) != RTC_ERROR_NONE) throw std::runtime_error("ceiling: BVH build failed");
}

EmbreeCeiling::~EmbreeCeiling() = default;

std::uint64_t EmbreeCeiling::trace_frame(const world::CameraPose& pose, int width, int height) const {
  const FloatCamera camera = float_camera(pose, width, height);
  RTCScene scene = impl_->top != nullptr ? impl_->top : impl_->scene;
  std::atomic<std::uint64_t> hits{0};
  const int tiles_x = (width + tile_side - 1) / tile_side;
  const int tiles_y = (height + tile_side - 1) / tile_side;
  tbb::parallel_for(
      tbb::blocked_range<int>(0, tiles_x * tiles_y, 1),
      [&](const tbb::blocked_range<int>& tiles) {
        for (int t = tiles.begin(); t != tiles.end(); ++t) {
          const int tile_x0 = (t % tiles_x) * tile_side, tile_y0 = (t / tiles_x) * tile_side;
          const int tile_x1 = std::min(tile_x0 + tile_side, width);
          const int tile_y1 = std::min(tile_y0 + tile_side, height);
          RTCIntersectContext context;
          rtcInitIntersectContext(&context);
          context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
          std::uint64_t tile_hits = 0;
          for (int y0 = tile_y0; y0 < tile_y1; y0 += packet_side) {
            for (int x0 = tile_x0; x0 < tile_x1; x0 += packet_side) {
              alignas(64) int valid[packet_size];
              alignas(64) RTCRayHit16 packet;
              for (int lane = 0; lane < packet_size; ++lane) {
                const int x = x0 + lane % packet_side;
                const int y = y0 + lane / packet_side;
                const bool inside = x < tile_x1 && y < tile_y1;
                valid[lane] = inside ? -1 : 0;
                const float px = static_cast<float>(x) + 0.5f;
                const float py = static_cast<float>(y) + 0.5f;
                packet.ray.org_x[lane] = camera.origin[0];
                packet.ray.org_y[lane] = camera.origin[1];
                packet.ray.org_z[lane] = camera.origin[2];
                packet.ray.dir_x[lane] = camera.corner[0] + px * camera.step_x[0] + py * camera.step_y[0];
                packet.ray.dir_y[lane] = camera.corner[1] + px * camera.step_x[1] + py * camera.step_y[1];
                packet.ray.dir_z[lane] = camera.corner[2] + px * camera.step_x[2] + py * camera.step_y[2];
                packet.ray.tnear[lane] = 0.0f;
                // Lanes past the tile edge hold an empty segment (Embree reads every lane).
                packet.ray.tfar[lane] = inside ? std::numeric_limits<float>::infinity() : -1.0f;
                packet.ray.time[lane] = 0.0f;
                packet.ray.mask[lane] = 0xFFFFFFFFu;
                packet.ray.id[lane] = static_cast<unsigned>(lane);
                packet.ray.flags[lane] = 0;
                packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
                packet.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
              }
              rtcIntersect16(valid, scene, &context, &packet);
              for (int lane = 0; lane < packet_size; ++lane)
                tile_hits += (valid[lane] != 0 && packet.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID);
            }
          }
          hits.fetch_add(tile_hits, std::memory_order_relaxed);
        }
      },
      tbb::simple_partitioner());
  return hits.load();
}

}  // namespace pace::bench
