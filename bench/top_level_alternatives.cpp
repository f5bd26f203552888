#include "top_level_alternatives.h"

#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <embree3/rtcore.h>
#include <tbb/parallel_for.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "pace/world/look_at.h"

namespace pace::bench {
namespace {

constexpr float infinity = std::numeric_limits<float>::infinity();

struct Placement {
  glm::mat4 object_from_world;  // refitted_user_instances only
  glm::vec3 centre;
};

// What the user-geometry callbacks read: the sphere's own scene and every instance's placement.
struct UserInstances {
  RTCScene sphere = nullptr;
  const std::vector<Placement>* placements = nullptr;
  float radius = 0;
};

glm::vec3 ray_origin(RTCRayN* ray, unsigned n, unsigned i) {
  return {RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i)};
}
glm::vec3 ray_direction(RTCRayN* ray, unsigned n, unsigned i) {
  return {RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i)};
}

// Lane i of `ray` in the instance's object space, as one ray.
RTCRay object_space_ray(RTCRayN* ray, unsigned n, unsigned i, const Placement& placement) {
  const glm::vec3 origin = glm::vec3(placement.object_from_world * glm::vec4(ray_origin(ray, n, i), 1.0f));
  const glm::vec3 direction = glm::mat3(placement.object_from_world) * ray_direction(ray, n, i);
  RTCRay local{};
  local.org_x = origin.x, local.org_y = origin.y, local.org_z = origin.z;
  local.dir_x = direction.x, local.dir_y = direction.y, local.dir_z = direction.z;
  local.tnear = RTCRayN_tnear(ray, n, i);
  local.tfar = RTCRayN_tfar(ray, n, i);
  local.mask = ~0u;
  return local;
}

// Embree hands the callbacks whole packets (8 lanes here, AVX2); each valid lane is traced on its
// own into the sphere's scene. (Passing the lanes on as one rtcIntersect8 call was measured about 8%
// faster: not what makes this way 3x slower at 1,000 instances.)
void intersect_instance(const RTCIntersectFunctionNArguments* args) {
  const auto& user = *static_cast<const UserInstances*>(args->geometryUserPtr);
  const Placement& placement = (*user.placements)[args->primID];
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    RTCRayHit local{};
    local.ray = object_space_ray(ray, args->N, i, placement);
    local.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    args->context->instID[0] = args->primID;
    rtcIntersect1(user.sphere, args->context, &local);
    args->context->instID[0] = RTC_INVALID_GEOMETRY_ID;
    if (local.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
    RTCRayN_tfar(ray, args->N, i) = local.ray.tfar;
    RTCHitN_geomID(hit, args->N, i) = local.hit.geomID;
    RTCHitN_primID(hit, args->N, i) = local.hit.primID;
    RTCHitN_instID(hit, args->N, i, 0) = args->primID;
    RTCHitN_u(hit, args->N, i) = local.hit.u;
    RTCHitN_v(hit, args->N, i) = local.hit.v;
    RTCHitN_Ng_x(hit, args->N, i) = local.hit.Ng_x;
    RTCHitN_Ng_y(hit, args->N, i) = local.hit.Ng_y;
    RTCHitN_Ng_z(hit, args->N, i) = local.hit.Ng_z;
  }
}

void occlude_by_instance(const RTCOccludedFunctionNArguments* args) {
  const auto& user = *static_cast<const UserInstances*>(args->geometryUserPtr);
  const Placement& placement = (*user.placements)[args->primID];
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    RTCRay local = object_space_ray(args->ray, args->N, i, placement);
    rtcOccluded1(user.sphere, args->context, &local);
    if (local.tfar < 0.0f) RTCRayN_tfar(args->ray, args->N, i) = -infinity;
  }
}

void instance_bounds(const RTCBoundsFunctionArguments* args) {
  const auto& user = *static_cast<const UserInstances*>(args->geometryUserPtr);
  const glm::vec3 centre = (*user.placements)[args->primID].centre;
  *args->bounds_o = RTCBounds{centre.x - user.radius, centre.y - user.radius, centre.z - user.radius, 0,
                              centre.x + user.radius, centre.y + user.radius, centre.z + user.radius, 0};
}

}  // namespace

struct MovingSpheres::Impl {
  TopLevelKind kind;
  int side = 1;      // spheres per grid row
  float radius = 0;  // as frame_benchmark's instances scene: 0.4 of a grid step of 10 / side
  RTCDevice device = nullptr;
  RTCScene sphere = nullptr;  // one sphere at the origin (instances)
  RTCScene top = nullptr;
  std::vector<RTCGeometry> geometries;  // the instances, or the one user geometry, or the points
  std::vector<Placement> placements;
  UserInstances user;

  ~Impl() {
    for (RTCGeometry geometry : geometries) rtcReleaseGeometry(geometry);
    if (top != nullptr) rtcReleaseScene(top);
    if (sphere != nullptr) rtcReleaseScene(sphere);
    if (device != nullptr) rtcReleaseDevice(device);
  }

  RTCGeometry new_points(unsigned count) const {
    RTCGeometry points = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* xyzr = static_cast<float*>(
        rtcSetNewGeometryBuffer(points, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), count));
    if (xyzr == nullptr) throw std::runtime_error("moving spheres: buffer allocation failed");
    for (unsigned i = 0; i < count; ++i) xyzr[4 * i] = xyzr[4 * i + 1] = xyzr[4 * i + 2] = 0, xyzr[4 * i + 3] = radius;
    return points;
  }
};

MovingSpheres::MovingSpheres(TopLevelKind kind, int count) : impl_(std::make_unique<Impl>()) {
  if (count < 1) throw std::runtime_error("moving spheres: at least one");
  Impl& s = *impl_;
  s.kind = kind;
  s.side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  s.radius = 0.4f * 10.0f / static_cast<float>(s.side);
  s.placements.resize(static_cast<std::size_t>(count));
  s.device = rtcNewDevice(nullptr);
  if (s.device == nullptr) throw std::runtime_error("moving spheres: rtcNewDevice failed");
  s.top = rtcNewScene(s.device);
  if (kind == TopLevelKind::rebuilt_instances) {
    rtcSetSceneFlags(s.top, RTC_SCENE_FLAG_ROBUST);            // as pace's top-level scene
    rtcSetSceneBuildQuality(s.top, RTC_BUILD_QUALITY_MEDIUM);  // as pace's top-level scene
  } else {
    // Embree 3 refits a geometry built with REFIT quality only in a dynamic, low-quality scene
    // (its two-level builder); otherwise it rebuilds, as for instances.
    rtcSetSceneFlags(s.top, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_DYNAMIC);
    rtcSetSceneBuildQuality(s.top, RTC_BUILD_QUALITY_LOW);
  }
  if (kind != TopLevelKind::refitted_points) {
    s.sphere = rtcNewScene(s.device);
    rtcSetSceneFlags(s.sphere, RTC_SCENE_FLAG_ROBUST);
    RTCGeometry one = s.new_points(1);
    rtcCommitGeometry(one);
    rtcAttachGeometry(s.sphere, one);
    rtcReleaseGeometry(one);
    rtcCommitScene(s.sphere);
  }
  if (kind == TopLevelKind::rebuilt_instances) {
    for (int i = 0; i < count; ++i) {
      RTCGeometry instance = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_INSTANCE);
      rtcSetGeometryInstancedScene(instance, s.sphere);
      rtcAttachGeometryByID(s.top, instance, static_cast<unsigned>(i));
      s.geometries.push_back(instance);
    }
  } else if (kind == TopLevelKind::refitted_user_instances) {
    s.user = UserInstances{s.sphere, &s.placements, s.radius};
    RTCGeometry instances = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(instances, static_cast<unsigned>(count));
    rtcSetGeometryUserData(instances, &s.user);
    rtcSetGeometryBoundsFunction(instances, instance_bounds, nullptr);
    rtcSetGeometryIntersectFunction(instances, intersect_instance);
    rtcSetGeometryOccludedFunction(instances, occlude_by_instance);
    rtcSetGeometryBuildQuality(instances, RTC_BUILD_QUALITY_REFIT);
    rtcAttachGeometry(s.top, instances);
    s.geometries.push_back(instances);
  } else {
    RTCGeometry points = s.new_points(static_cast<unsigned>(count));
    rtcSetGeometryBuildQuality(points, RTC_BUILD_QUALITY_REFIT);
    rtcAttachGeometry(s.top, points);
    s.geometries.push_back(points);
  }
  move_to(0);
  if (rtcGetDeviceError(s.device) != RTC_ERROR_NONE) throw std::runtime_error("moving spheres: Embree failed");
}

MovingSpheres::~MovingSpheres() = default;

void MovingSpheres::move_to(int frame) {
  Impl& s = *impl_;
  const float step = 40.0f / static_cast<float>(s.side);
  for (std::size_t i = 0; i < s.placements.size(); ++i) {
    const float angle = 0.13f * static_cast<float>(frame) + 0.7f * static_cast<float>(i);
    const auto column = static_cast<float>(i % static_cast<std::size_t>(s.side));
    const auto row = static_cast<float>(i / static_cast<std::size_t>(s.side));
    const glm::vec3 centre(-20 + step * column + 0.25f * step * (1 + std::cos(angle)), 0,
                           -20 + step * row + 0.25f * step * (1 + std::sin(angle)));
    const glm::mat4 world = glm::rotate(glm::translate(glm::mat4(1.0f), centre), angle, glm::vec3(0, 1, 0));
    // Only the callbacks need the inverse: the other kinds' updates stay what Embree alone does.
    const bool inverted = s.kind == TopLevelKind::refitted_user_instances;
    s.placements[i] = Placement{inverted ? glm::inverse(world) : glm::mat4(1.0f), centre};
    if (s.kind == TopLevelKind::rebuilt_instances) {
      float columns[12];
      for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 3; ++r) columns[3 * c + r] = world[c][r];
      }
      rtcSetGeometryTransform(s.geometries[i], 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, columns);
      rtcCommitGeometry(s.geometries[i]);
    }
  }
  if (s.kind == TopLevelKind::refitted_points) {
    auto* xyzr = static_cast<float*>(rtcGetGeometryBufferData(s.geometries[0], RTC_BUFFER_TYPE_VERTEX, 0));
    for (std::size_t i = 0; i < s.placements.size(); ++i) {
      const glm::vec3 c = s.placements[i].centre;
      xyzr[4 * i] = c.x, xyzr[4 * i + 1] = c.y, xyzr[4 * i + 2] = c.z;
    }
    rtcUpdateGeometryBuffer(s.geometries[0], RTC_BUFFER_TYPE_VERTEX, 0);
  }
  if (s.kind != TopLevelKind::rebuilt_instances) rtcCommitGeometry(s.geometries[0]);
  rtcCommitScene(s.top);
}

std::uint64_t MovingSpheres::trace(int width, int height) const {
  const RTCScene top = impl_->top;
  const glm::vec3 eye(0, 30, 30);  // frame_benchmark's instances camera: looking at the origin, 50 degrees
  const world::LookAtBasis basis = world::look_at_basis(glm::dvec3(eye), glm::dvec3(0), glm::dvec3(0, 1, 0));
  const glm::vec3 forward(basis.forward), right(basis.right), up(basis.up);
  const float half_height = std::tan(glm::radians(25.0f)), aspect = static_cast<float>(width) / height;
  const glm::vec3 to_light = glm::normalize(glm::vec3(1, 2, 1));
  const int tiles_x = width / 16, tiles_y = height / 8;
  std::atomic<std::uint64_t> counted{0};
  tbb::parallel_for(0, tiles_x * tiles_y, [&](int tile) {
    const int tx = tile % tiles_x, ty = tile / tiles_x;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    std::uint64_t tile_count = 0;
    for (int y0 = 8 * ty; y0 < 8 * ty + 8; y0 += 4) {
      for (int x0 = 16 * tx; x0 < 16 * tx + 16; x0 += 4) {
        alignas(64) RTCRayHit16 camera{};
        alignas(64) int valid[16];
        for (int lane = 0; lane < 16; ++lane) {
          const float sx = (2.0f * (x0 + lane % 4 + 0.5f) / width - 1) * half_height * aspect;
          const float sy = (1 - 2.0f * (y0 + lane / 4 + 0.5f) / height) * half_height;
          const glm::vec3 d = forward + sx * right + sy * up;
          valid[lane] = -1;
          camera.ray.org_x[lane] = eye.x, camera.ray.org_y[lane] = eye.y, camera.ray.org_z[lane] = eye.z;
          camera.ray.dir_x[lane] = d.x, camera.ray.dir_y[lane] = d.y, camera.ray.dir_z[lane] = d.z;
          camera.ray.tfar[lane] = infinity;
          camera.ray.mask[lane] = ~0u;
          camera.hit.geomID[lane] = camera.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, top, &context, &camera);
        alignas(64) RTCRay16 shadow{};
        alignas(64) int lit[16];
        bool any = false;
        for (int lane = 0; lane < 16; ++lane) {
          const bool hit = camera.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID;
          const float t = hit ? camera.ray.tfar[lane] : 0.0f;
          lit[lane] = hit ? -1 : 0;
          any |= hit;
          tile_count += hit ? 1 : 0;
          shadow.org_x[lane] = eye.x + t * camera.ray.dir_x[lane];
          shadow.org_y[lane] = eye.y + t * camera.ray.dir_y[lane];
          shadow.org_z[lane] = eye.z + t * camera.ray.dir_z[lane];
          shadow.dir_x[lane] = to_light.x, shadow.dir_y[lane] = to_light.y, shadow.dir_z[lane] = to_light.z;
          shadow.tnear[lane] = 1e-3f;
          shadow.tfar[lane] = infinity;
          shadow.mask[lane] = ~0u;
        }
        if (!any) continue;
        RTCIntersectContext shadow_context;
        rtcInitIntersectContext(&shadow_context);
        rtcOccluded16(lit, top, &shadow_context, &shadow);
        for (int lane = 0; lane < 16; ++lane) tile_count += lit[lane] == -1 && shadow.tfar[lane] < 0.0f ? 1 : 0;
      }
    }
    counted += tile_count;
  });
  return counted;
}

}  // namespace pace::bench
