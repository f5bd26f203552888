#pragma once
// What shading knows about the primary hits of one packet. Two parts:
//  - the material of each hit, read lane by lane by surface_material(): this is where materials
//    grow (textures, vertex colours, emission...); it sees one hit at a time;
//  - the geometry (position, normals, shadow-ray offset), computed for all lanes at once in
//    Embree's structure-of-arrays layout, so that the compiler runs it in SIMD.
// Shading (shading.h) uses only the SurfacePacket.

#include <cstdint>

#include <glm/glm.hpp>

#include "frame_context.h"
#include "ray_packet.h"

namespace pace::trace {

// One value per lane.
using LaneFloats = float[packet_size];
using LaneInts = std::int32_t[packet_size];

// The material of the hit in `lane` of `packet` (which hit): the instance's constant albedo, or
// its prototype's materials at the hit (textures, vertex colours, emission) times its colour.
inline MaterialSample surface_material(const FrameContext& frame, const RayHitPacket& packet, int lane) noexcept {
  const InstanceShading& instance = frame.instances[packet.hit.instID[0][lane]];
  if (instance.materials == nullptr) return {instance.albedo, glm::vec3(0.0f)};
  const MaterialSample sample =
      instance.materials->sample(packet.hit.primID[lane], packet.hit.u[lane], packet.hit.v[lane]);
  return {instance.albedo * sample.albedo, sample.emissive};
}

// How much of the surfaces shading needs: without lights only the materials.
enum class SurfaceDetail { material, full };

struct alignas(64) SurfacePacket {
  LaneMask hits = 0;  // lanes whose ray hit; the rest hold finite placeholders
  LaneInts hit;       // the same, per lane: -1 hit, 0 not (lane_math.h)
  // Materials.
  LaneFloats albedo_r, albedo_g, albedo_b;
  LaneFloats emissive_r, emissive_g, emissive_b;  // linear radiance; set only when the frame has emission
  // Geometry (SurfaceDetail::full), world space.
  LaneFloats position_x, position_y, position_z;
  LaneFloats geometric_x, geometric_y, geometric_z;  // unit, facing the viewer
  LaneFloats shading_x, shading_y, shading_z;        // unit, same side as the geometric normal
  LaneFloats offset;                                 // shadow ray origin offset along the geometric normal, world units
  LaneFloats time;                                   // the ray's fraction of the shutter interval
};

// Fills `surfaces` for the lanes of `packet` in `hits` (the primary rays that hit).
void read_surfaces(const FrameContext& frame, const RayHitPacket& packet, LaneMask hits, SurfaceDetail detail,
                   SurfacePacket& surfaces) noexcept;

}  // namespace pace::trace
