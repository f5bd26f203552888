#pragma once
// Hits named as shading and the passes read them, whatever levels the frame's scene has
// (FrameContext::levels): instID[0] the instance's index in the frame, geomID 0 (the geometry in
// its prototype). Triangle and barycentric coordinates are left as Embree gave them: a baked mesh
// keeps its prototype's triangles in their order.

#include "frame_context.h"
#include "ray_packet.h"

namespace pace::trace {

inline void name_hit_instances(const FrameContext& frame, RayHitPacket& packet) noexcept {
  if (frame.levels == FrameContext::HitLevels::instanced) return;
  const bool mixed = frame.levels == FrameContext::HitLevels::mixed;
  for (int lane = 0; lane < packet_size; ++lane) {
    const unsigned geometry = packet.hit.geomID[lane];
    if (geometry == RTC_INVALID_GEOMETRY_ID) continue;
    const unsigned top = packet.hit.instID[0][lane];
    packet.hit.instID[0][lane] = mixed && top != 0 ? frame.top_instances[top] : frame.still_instances[geometry];
    packet.hit.geomID[lane] = 0;
  }
}

}  // namespace pace::trace
