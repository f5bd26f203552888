#pragma once
// Shading of one packet's primary hits: Lambert reflection of the ambient light and of every
// directional, point and spot light, each light's visibility traced as one shadow packet, plus the
// materials' emission. It works on
// the SurfacePacket only (surface.h), lane-parallel, so materials extend the surface, not this.

#include <cstdint>

#include "frame_context.h"
#include "ray_packet.h"
#include "surface.h"

namespace pace::trace {

// Linear RGB per lane.
struct alignas(64) PacketRadiance {
  LaneFloats r, g, b;
};

// What shading needs of the surfaces for this frame's lights.
[[nodiscard]] inline SurfaceDetail surface_detail_for(const FrameContext& frame) noexcept {
  return frame.shadow_lights.empty() ? SurfaceDetail::material : SurfaceDetail::full;
}

// Sets radiance for every lane: the background where the ray missed, the reflected light where it
// hit (surfaces read with surface_detail_for(frame)). `shadow` is scratch space for the shadow
// packets, prepared once with prepare_shadow_packet(). Returns the shadow rays traced.
std::uint64_t shade_packet(const FrameContext& frame, const SurfacePacket& surfaces, RayPacket& shadow,
                           PacketRadiance& radiance) noexcept;

// The shadow-packet fields no light changes.
void prepare_shadow_packet(RayPacket& shadow) noexcept;

}  // namespace pace::trace
