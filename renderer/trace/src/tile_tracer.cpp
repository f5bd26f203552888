#include "tile_tracer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "sample_pattern.h"

namespace pace::render {
namespace {

// A packet covers packet_side x packet_side pixels: one coherent bundle for rtcIntersect16.
constexpr int packet_side = 4;
constexpr int packet_size = packet_side * packet_side;
constexpr int lane_on = -1;  // Embree's packet validity mask: -1 active, 0 inactive
constexpr float infinity = std::numeric_limits<float>::infinity();
// Shadow rays start this far off the surface, relative to the hit's coordinate magnitude,
// so that single-precision hits do not shadow themselves.
constexpr float relative_shadow_offset = 2e-4f;

// What shading needs to know about one lane's primary hit.
struct SurfacePoint {
  glm::vec3 position;
  glm::vec3 geometric_normal;  // unit, world, facing the viewer
  glm::vec3 shading_normal;    // unit, world, same side as geometric_normal
  glm::vec3 albedo;
  float offset;  // shadow ray origin offset along geometric_normal, world units
  float time;
};

glm::vec3 safe_normalize(glm::vec3 v, glm::vec3 fallback) noexcept {
  const float length = glm::length(v);
  return (length > 0.0f && std::isfinite(length)) ? v / length : fallback;
}

// Object-space normals to world space: the inverse transpose of the instance's linear part at
// the ray's time (Embree interpolates instance matrices linearly between time steps).
glm::mat3 normal_matrix_at(const InstanceShading& instance, float time) noexcept {
  if (!instance.moving) return instance.normal_matrix;
  const glm::mat3 linear = instance.linear_open * (1.0f - time) + instance.linear_close * time;
  const float determinant = glm::determinant(linear);
  if (!(std::abs(determinant) > 0.0f) || !std::isfinite(determinant)) return instance.normal_matrix;
  return glm::transpose(glm::inverse(linear));
}

SurfacePoint surface_point(const FrameContext& frame, const RTCRayHit16& packet, int lane) noexcept {
  const RTCRay16& ray = packet.ray;
  const RTCHit16& hit = packet.hit;
  const glm::vec3 direction(ray.dir_x[lane], ray.dir_y[lane], ray.dir_z[lane]);
  const glm::vec3 origin(ray.org_x[lane], ray.org_y[lane], ray.org_z[lane]);
  const InstanceShading& instance = frame.instances[hit.instID[0][lane]];
  const glm::mat3 to_world = normal_matrix_at(instance, ray.time[lane]);

  SurfacePoint point;
  point.position = origin + ray.tfar[lane] * direction;
  point.time = ray.time[lane];
  point.albedo = instance.albedo;
  glm::vec3 geometric =
      safe_normalize(to_world * glm::vec3(hit.Ng_x[lane], hit.Ng_y[lane], hit.Ng_z[lane]), -direction);
  if (glm::dot(geometric, direction) > 0.0f) geometric = -geometric;  // two-sided: face the viewer
  glm::vec3 shading = geometric;
  if (instance.mesh != nullptr && !instance.mesh->normals.empty()) {
    const std::uint32_t* corners = &instance.mesh->indices[3 * static_cast<std::size_t>(hit.primID[lane])];
    const float u = hit.u[lane];
    const float v = hit.v[lane];
    const glm::vec3 interpolated = (1.0f - u - v) * instance.mesh->normals[corners[0]] +
                                   u * instance.mesh->normals[corners[1]] + v * instance.mesh->normals[corners[2]];
    shading = safe_normalize(to_world * interpolated, geometric);
    if (glm::dot(shading, geometric) < 0.0f) shading = -shading;
  }
  point.geometric_normal = geometric;
  point.shading_normal = shading;
  const glm::vec3 magnitude = glm::abs(point.position);
  point.offset = relative_shadow_offset * (1.0f + std::max({magnitude.x, magnitude.y, magnitude.z}));
  return point;
}

// Gives an inactive lane an empty ray segment. Embree's AVX2 kernels trace a 16-wide packet as two
// 8-wide halves and read tnear/tfar of every lane, masked or not (its debug build asserts
// tnear >= 0 on them), so an inactive lane must not hold uninitialised floats.
void disable_lane(RTCRay16& ray, int lane) noexcept {
  ray.org_x[lane] = ray.org_y[lane] = ray.org_z[lane] = 0.0f;
  ray.dir_x[lane] = ray.dir_y[lane] = 0.0f;
  ray.dir_z[lane] = 1.0f;
  ray.tnear[lane] = 0.0f;
  ray.tfar[lane] = -infinity;
  ray.time[lane] = 0.0f;
  ray.mask[lane] = 0;
  ray.id[lane] = static_cast<unsigned>(lane);
  ray.flags[lane] = 0;
}

// Adds one light's unshadowed Lambert term for every lane in `lit`, tracing one shadow packet.
std::uint64_t add_light(const FrameContext& frame, const ShadowLight& light, const std::array<bool, packet_size>& lit,
                        const std::array<SurfacePoint, packet_size>& points,
                        std::array<glm::vec3, packet_size>& radiance) noexcept {
  alignas(64) int valid[packet_size];
  alignas(64) RTCRay16 shadow;
  std::array<glm::vec3, packet_size> contribution{};
  std::uint64_t rays = 0;
  for (int lane = 0; lane < packet_size; ++lane) {
    valid[lane] = 0;
    disable_lane(shadow, lane);
    if (!lit[lane]) continue;
    const SurfacePoint& p = points[lane];
    glm::vec3 towards = light.towards_light;
    float distance = infinity;
    float falloff = 1.0f;
    if (light.is_point) {
      const glm::vec3 to_light = light.position - p.position;
      const float squared = glm::dot(to_light, to_light);
      if (!(squared > 0.0f) || !std::isfinite(squared)) continue;
      distance = std::sqrt(squared);
      towards = to_light / distance;
      falloff = 1.0f / squared;
    }
    const float cosine = glm::dot(p.shading_normal, towards);
    // Lights below the geometric surface are blocked by the surface itself.
    if (!(cosine > 0.0f) || !(glm::dot(p.geometric_normal, towards) > 0.0f)) continue;
    const glm::vec3 origin = p.position + p.offset * p.geometric_normal;
    shadow.org_x[lane] = origin.x;
    shadow.org_y[lane] = origin.y;
    shadow.org_z[lane] = origin.z;
    shadow.dir_x[lane] = towards.x;
    shadow.dir_y[lane] = towards.y;
    shadow.dir_z[lane] = towards.z;
    shadow.tnear[lane] = 0.0f;
    shadow.tfar[lane] = light.is_point ? std::max(0.0f, distance - p.offset) : infinity;
    shadow.time[lane] = p.time;
    shadow.mask[lane] = 0xFFFFFFFFu;
    shadow.id[lane] = static_cast<unsigned>(lane);
    shadow.flags[lane] = 0;
    contribution[lane] = p.albedo * light.radiance * (cosine * falloff);
    valid[lane] = lane_on;
    ++rays;
  }
  if (rays == 0) return 0;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcOccluded16(valid, frame.scene, &context, &shadow);
  for (int lane = 0; lane < packet_size; ++lane) {
    // Embree marks an occluded ray by setting tfar to -inf.
    if (valid[lane] == lane_on && shadow.tfar[lane] >= 0.0f) radiance[lane] += contribution[lane];
  }
  return rays;
}

}  // namespace

RayCounts trace_tile(const FrameContext& frame, TileRect tile, Image& image) noexcept {
  RayCounts counts;
  const Camera& camera = *frame.camera;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  const float inverse_samples = 1.0f / static_cast<float>(frame.samples);

  for (int block_y = tile.y0; block_y < tile.y1; block_y += packet_side) {
    for (int block_x = tile.x0; block_x < tile.x1; block_x += packet_side) {
      std::array<glm::vec3, packet_size> sum{};
      std::array<int, packet_size> covered{};  // samples that hit geometry, per lane
      alignas(64) int valid[packet_size];
      for (int lane = 0; lane < packet_size; ++lane) {
        const int x = block_x + lane % packet_side;
        const int y = block_y + lane / packet_side;
        valid[lane] = (x < tile.x1 && y < tile.y1) ? lane_on : 0;
      }
      for (int sample = 0; sample < frame.samples; ++sample) {
        alignas(64) RTCRayHit16 packet;
        for (int lane = 0; lane < packet_size; ++lane) {
          if (valid[lane] != lane_on) {
            disable_lane(packet.ray, lane);
            continue;
          }
          const int x = block_x + lane % packet_side;
          const int y = block_y + lane / packet_side;
          const PixelSample where = pixel_sample(x, y, sample, frame.samples, frame.strata_columns);
          const Ray ray = camera.ray(x + static_cast<double>(where.dx), y + static_cast<double>(where.dy));
          packet.ray.org_x[lane] = static_cast<float>(ray.origin.x);
          packet.ray.org_y[lane] = static_cast<float>(ray.origin.y);
          packet.ray.org_z[lane] = static_cast<float>(ray.origin.z);
          packet.ray.dir_x[lane] = static_cast<float>(ray.direction.x);
          packet.ray.dir_y[lane] = static_cast<float>(ray.direction.y);
          packet.ray.dir_z[lane] = static_cast<float>(ray.direction.z);
          packet.ray.tnear[lane] = 0.0f;
          packet.ray.tfar[lane] = infinity;
          packet.ray.time[lane] = frame.motion_blur ? where.time : 0.0f;
          packet.ray.mask[lane] = 0xFFFFFFFFu;
          packet.ray.id[lane] = static_cast<unsigned>(lane);
          packet.ray.flags[lane] = 0;
          packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
          packet.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
          ++counts.primary;
        }
        rtcIntersect16(valid, frame.scene, &context, &packet);

        std::array<glm::vec3, packet_size> radiance{};
        std::array<bool, packet_size> hit{};
        std::array<SurfacePoint, packet_size> points;
        for (int lane = 0; lane < packet_size; ++lane) {
          if (valid[lane] != lane_on) continue;
          if (packet.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) {
            radiance[lane] = frame.background;
            continue;
          }
          hit[lane] = true;
          points[lane] = surface_point(frame, packet, lane);
          radiance[lane] = points[lane].albedo * frame.ambient;
        }
        for (const ShadowLight& light : frame.shadow_lights) {
          counts.shadow += add_light(frame, light, hit, points, radiance);
        }
        for (int lane = 0; lane < packet_size; ++lane) {
          sum[lane] += radiance[lane];
          covered[lane] += hit[lane] ? 1 : 0;
        }
      }
      for (int lane = 0; lane < packet_size; ++lane) {
        if (valid[lane] != lane_on) continue;
        const int x = block_x + lane % packet_side;
        const int y = block_y + lane / packet_side;
        image.set_pixel(x, y, sum[lane] * inverse_samples,
                        static_cast<float>(covered[lane]) / static_cast<float>(frame.samples));
      }
    }
  }
  return counts;
}

}  // namespace pace::render
