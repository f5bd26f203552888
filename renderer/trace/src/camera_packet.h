#pragma once
// Camera rays for a packet of pixels, generated in float for all lanes at once from the frame's
// camera basis (Camera::ray_basis), rounded to float at each packet's corner so that the pixel
// position keeps its precision however large the image. Inline: the tile tracer calls these for
// every packet, where a call and the per-frame conversions cost as much as the rays' arithmetic.

#include <emmintrin.h>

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

// A frame's camera as packets read it: the per-pixel steps rounded to float once, the corners
// left to packet_basis(), in double. A perspective camera's steps of the origin are 0, so every
// packet's origin is the one at (0, 0), bit for bit (origin + x0 * 0 + y0 * 0 for x0, y0 >= 0).
struct PacketCamera {
  world::RayBasis rays;
  bool perspective = true;
  glm::vec3 origin_dx, origin_dy, direction_dx, direction_dy;
  PacketCamera(const world::RayBasis& basis, bool is_perspective) noexcept
      : rays(basis),
        perspective(is_perspective),
        origin_dx(basis.origin_dx),
        origin_dy(basis.origin_dy),
        direction_dx(basis.direction_dx),
        direction_dy(basis.direction_dy) {}
};

// The basis at pixel corner (x0, y0).
[[nodiscard]] inline PacketBasis packet_basis(const PacketCamera& camera, int x0, int y0) noexcept {
  const world::RayBasis& rays = camera.rays;
  const double px = x0, py = y0;
  return {glm::vec3(rays.origin + px * rays.origin_dx + py * rays.origin_dy),
          camera.origin_dx,
          camera.origin_dy,
          glm::vec3(rays.direction + px * rays.direction_dx + py * rays.direction_dy),
          camera.direction_dx,
          camera.direction_dy};
}

// Sets the fields no sample changes (tnear = the basis' near_t, time 0, mask, id, flags): once per
// packet buffer.
void prepare_camera_packet(RayHitPacket& packet, float near_t) noexcept;

// And a perspective camera's origin, which no packet changes: once per packet buffer, and then
// generate_camera_rays() with `perspective` leaves the origins alone.
void set_camera_origin(RayHitPacket& packet, const PacketCamera& camera) noexcept;

// Camera rays through (x0 + lane x + u[lane], y0 + lane y + v[lane]) for every lane, hit records
// reset; lanes not in `active` get an empty segment (tfar = -inf) on a finite ray. A perspective
// camera's origins are set_camera_origin()'s; an orthographic one's are set here. Four lanes at a
// time in SSE2 (x86-64's baseline), each lane computed as (corner + u * step_x) + v * step_y, the
// order and rounding of the scalar expression.
[[gnu::always_inline]] inline void camera_lanes(float corner, float step_x, float step_y, const float* u,
                                                const float* v, float* out) noexcept {
  const __m128 c = _mm_set1_ps(corner), sx = _mm_set1_ps(step_x), sy = _mm_set1_ps(step_y);
  for (int lane0 = 0; lane0 < packet_size; lane0 += 4) {
    const __m128 along_x = _mm_add_ps(c, _mm_mul_ps(_mm_loadu_ps(u + lane0), sx));
    _mm_store_ps(out + lane0, _mm_add_ps(along_x, _mm_mul_ps(_mm_loadu_ps(v + lane0), sy)));
  }
}

// Gives the lanes not in `active` an empty segment: out of line, since only packets at the
// image's right and bottom edges have such lanes (inlined, the compiler computes it for every packet).
[[gnu::noinline]] void empty_inactive_lanes(LaneMask active, RayPacket& ray) noexcept;

[[gnu::always_inline]] inline void generate_camera_rays(const PacketBasis& basis, bool perspective, const float* u,
                                                        const float* v, LaneMask active,
                                                        RayHitPacket& packet) noexcept {
  RayPacket& ray = packet.ray;
  camera_lanes(basis.direction.x, basis.direction_dx.x, basis.direction_dy.x, u, v, ray.dir_x);
  camera_lanes(basis.direction.y, basis.direction_dx.y, basis.direction_dy.y, u, v, ray.dir_y);
  camera_lanes(basis.direction.z, basis.direction_dx.z, basis.direction_dy.z, u, v, ray.dir_z);
  if (!perspective) {
    camera_lanes(basis.origin.x, basis.origin_dx.x, basis.origin_dy.x, u, v, ray.org_x);
    camera_lanes(basis.origin.y, basis.origin_dx.y, basis.origin_dy.y, u, v, ray.org_y);
    camera_lanes(basis.origin.z, basis.origin_dx.z, basis.origin_dy.z, u, v, ray.org_z);
  }
  const __m128i invalid = _mm_set1_epi32(static_cast<int>(RTC_INVALID_GEOMETRY_ID));
  for (int lane0 = 0; lane0 < packet_size; lane0 += 4) {
    _mm_store_si128(reinterpret_cast<__m128i*>(&packet.hit.geomID[lane0]), invalid);
    _mm_store_si128(reinterpret_cast<__m128i*>(&packet.hit.instID[0][lane0]), invalid);
  }
  for (int lane0 = 0; lane0 < packet_size; lane0 += 4) _mm_store_ps(&ray.tfar[lane0], _mm_set1_ps(infinity));
  if (active != all_lanes) empty_inactive_lanes(active, ray);
}

}  // namespace pace::trace
