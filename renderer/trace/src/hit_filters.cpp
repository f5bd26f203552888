#include "hit_filters.h"

namespace pace::trace {
namespace {

// What the geometry's user data is: the materials themselves (object space, the direction as it
// is: no arithmetic on the hot path of every masked prototype) or a BakedFilter (world space).
const PrototypeMaterials& filter_materials(const PrototypeMaterials& materials) noexcept { return materials; }
glm::vec3 object_direction(const PrototypeMaterials& /*materials*/, glm::vec3 direction) noexcept { return direction; }
const PrototypeMaterials& filter_materials(const BakedFilter& filter) noexcept { return *filter.materials; }
glm::vec3 object_direction(const BakedFilter& filter, glm::vec3 direction) noexcept {
  return filter.to_object * direction;
}

// Intersection rays are camera rays (shadow rays only ask for occlusion).
template <class UserData>
void filter_camera_hits(const RTCFilterFunctionNArguments* args) noexcept {
  const auto& data = *static_cast<const UserData*>(args->geometryUserPtr);
  const PrototypeMaterials& materials = filter_materials(data);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const glm::vec3 direction(RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                              RTCRayN_dir_z(args->ray, args->N, i));
    if (!materials.is_seen(RTCHitN_primID(args->hit, args->N, i), RTCHitN_u(args->hit, args->N, i),
                           RTCHitN_v(args->hit, args->N, i), object_direction(data, direction)))
      args->valid[i] = 0;
  }
}

template <class UserData>
void filter_shadow_hits(const RTCFilterFunctionNArguments* args) noexcept {
  const PrototypeMaterials& materials = filter_materials(*static_cast<const UserData*>(args->geometryUserPtr));
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    if (!materials.is_opaque(RTCHitN_primID(args->hit, args->N, i), RTCHitN_u(args->hit, args->N, i),
                             RTCHitN_v(args->hit, args->N, i)))
      args->valid[i] = 0;
  }
}

template <class UserData>
void set_filters(RTCGeometry geometry, const PrototypeMaterials& materials, const UserData& data) noexcept {
  if (!materials.filters_camera_rays() && !materials.filters_shadow_rays()) return;
  rtcSetGeometryUserData(geometry, const_cast<UserData*>(&data));
  if (materials.filters_camera_rays()) rtcSetGeometryIntersectFilterFunction(geometry, filter_camera_hits<UserData>);
  if (materials.filters_shadow_rays()) rtcSetGeometryOccludedFilterFunction(geometry, filter_shadow_hits<UserData>);
}

}  // namespace

void set_object_space_filters(RTCGeometry geometry, const PrototypeMaterials& materials) noexcept {
  set_filters(geometry, materials, materials);
}

void set_world_space_filters(RTCGeometry geometry, const BakedFilter& filter) noexcept {
  set_filters(geometry, *filter.materials, filter);
}

}  // namespace pace::trace
