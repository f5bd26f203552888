#pragma once
// Everything the tile tracer reads while rendering one frame, prepared once per frame in
// single precision (Embree's).

#include <cstdint>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "material_shading.h"
#include "pace/world/camera.h"
#include "pace/world/frame_description.h"
#include "sample_pattern.h"

namespace pace::trace {

struct InstanceShading {
  const world::TriangleMesh* mesh = nullptr;  // null for spheres
  bool interpolate_normals = false;           // mesh has vertex normals that are not just its face normals
  // The instance colour, times the prototype's constant material colour when it has no
  // PrototypeMaterials; else the instance colour alone, which multiplies what `materials` give.
  glm::vec3 albedo{0.8f};
  const PrototypeMaterials* materials = nullptr;
  glm::mat3 normal_matrix{1.0f};  // inverse transpose of transform_open's linear part
  glm::mat3 linear_open{1.0f};    // linear parts, for interpolating a moving instance
  glm::mat3 linear_close{1.0f};
  bool moving = false;  // motion blur on and transform_close differs
};

// A directional, point or spot light, ready for shading.
struct ShadowLight {
  bool is_point = false;                      // point or spot: placed at `position`
  glm::vec3 towards_light{0.0f, 1.0f, 0.0f};  // directional: unit vector from surface to light
  glm::vec3 position{0.0f};                   // point light position, world
  glm::vec3 radiance{0.0f};                   // colour x intensity (point: at unit distance)
  float inverse_range = 0.0f;                 // point, spot: 1 / range; 0: unlimited
  bool is_spot = false;
  glm::vec3 spot_direction{0.0f, -1.0f, 0.0f};  // spot: unit, the way the light travels
  float cone_scale = 0.0f;                      // spot: KHR_lights_punctual's lightAngleScale
  float cone_offset = 0.0f;                     // spot: and lightAngleOffset
};

struct AovContext;

struct FrameContext {
  RTCScene scene = nullptr;
  // How a hit's Embree IDs name the frame's instance (hit_instances.h): the top level's geometry ID
  // is the instance's index (instanced); the scene is the still scene itself, its geometry ID g
  // being instance still_instances[g] (still_only, still_layer.h); or the top level's geometry 0 is
  // the still scene and its geometry j > 0 instance top_instances[j] (mixed).
  enum class HitLevels { instanced, still_only, mixed };
  HitLevels levels = HitLevels::instanced;
  std::vector<std::uint32_t> still_instances;
  std::vector<std::uint32_t> top_instances;
  world::RayBasis camera_rays;  // this frame's camera (Camera::ray_basis)
  bool perspective = true;
  const SamplePattern* samples = nullptr;
  std::vector<InstanceShading> instances;  // by instance geometry ID
  std::vector<ShadowLight> shadow_lights;
  glm::vec3 ambient{0.0f};  // sum of ambient colour x intensity
  glm::vec3 background{0.0f};
  bool motion_blur = false;
  bool emission = false;             // some instance's materials emit: shading adds SurfacePacket's emissive
  const AovContext* aovs = nullptr;  // the passes beside the beauty (aov_film.h); null: beauty only
};

}  // namespace pace::trace
