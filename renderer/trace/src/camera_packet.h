#pragma once
// Camera rays for a packet of pixels, generated in float for all lanes at once from the frame's
// camera basis (Camera::ray_basis), rounded to float at each packet's corner so that the pixel
// position keeps its precision however large the image.

#include <glm/glm.hpp>

#include "lane_math.h"
#include "pace/world/camera.h"
#include "ray_packet.h"

namespace pace::trace {

// Lane i covers pixel (x0 + lane_offsets.ix[i], y0 + lane_offsets.iy[i]) of its packet.
struct LaneOffsets {
  float x[packet_size];
  float y[packet_size];
  int ix[packet_size];
  int iy[packet_size];
  constexpr LaneOffsets() : x(), y(), ix(), iy() {
    for (int lane = 0; lane < packet_size; ++lane) {
      ix[lane] = lane % packet_width;
      iy[lane] = lane / packet_width;
      x[lane] = static_cast<float>(ix[lane]);
      y[lane] = static_cast<float>(iy[lane]);
    }
  }
};
inline constexpr LaneOffsets lane_offsets;

// The camera's ray basis at a packet's top-left pixel corner, rounded to float: lane rays are
// then generated in float from offsets below packet_width, without losing the pixel position.
struct PacketBasis {
  glm::vec3 origin, origin_dx, origin_dy, direction, direction_dx, direction_dy;
};

// The basis at pixel corner (x0, y0).
PacketBasis packet_basis(const world::RayBasis& rays, int x0, int y0) noexcept;

// Sets the fields no sample changes (tnear = the basis' near_t, time 0, mask, id, flags): once per
// packet buffer.
void prepare_camera_packet(RayHitPacket& packet, float near_t) noexcept;

// Camera rays through (x0 + lane x + u[lane], y0 + lane y + v[lane]) for every lane, hit records
// reset; lanes whose `active` bits are 0 get an empty segment (tfar = -inf) on a finite ray.
void generate_camera_rays(const PacketBasis& basis, bool perspective, const float* u, const float* v,
                          const LaneBits* active, RayHitPacket& packet) noexcept;

}  // namespace pace::trace
