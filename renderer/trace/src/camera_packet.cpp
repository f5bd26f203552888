#include "camera_packet.h"

namespace pace::trace {

PacketBasis packet_basis(const world::RayBasis& rays, int x0, int y0) noexcept {
  const double px = x0, py = y0;
  return {glm::vec3(rays.origin + px * rays.origin_dx + py * rays.origin_dy),
          glm::vec3(rays.origin_dx),
          glm::vec3(rays.origin_dy),
          glm::vec3(rays.direction + px * rays.direction_dx + py * rays.direction_dy),
          glm::vec3(rays.direction_dx),
          glm::vec3(rays.direction_dy)};
}

void prepare_camera_packet(RayHitPacket& packet, float near_t) noexcept {
  poison_packet(packet.ray);
  for (int lane = 0; lane < packet_size; ++lane) {
    packet.ray.tnear[lane] = near_t;
    packet.ray.time[lane] = 0.0f;
    packet.ray.mask[lane] = 0xFFFFFFFFu;
    packet.ray.id[lane] = static_cast<unsigned>(lane);
    packet.ray.flags[lane] = 0;
  }
}

void generate_camera_rays(const PacketBasis& basis, bool perspective, const float* u, const float* v,
                          const LaneBits* active, RayHitPacket& packet) noexcept {
  RayPacket& ray = packet.ray;
  for (int lane = 0; lane < packet_size; ++lane) {
    ray.dir_x[lane] = basis.direction.x + u[lane] * basis.direction_dx.x + v[lane] * basis.direction_dy.x;
    ray.dir_y[lane] = basis.direction.y + u[lane] * basis.direction_dx.y + v[lane] * basis.direction_dy.y;
    ray.dir_z[lane] = basis.direction.z + u[lane] * basis.direction_dx.z + v[lane] * basis.direction_dy.z;
  }
  if (perspective) {
    for (int lane = 0; lane < packet_size; ++lane) {
      ray.org_x[lane] = basis.origin.x;
      ray.org_y[lane] = basis.origin.y;
      ray.org_z[lane] = basis.origin.z;
    }
  } else {
    for (int lane = 0; lane < packet_size; ++lane) {
      ray.org_x[lane] = basis.origin.x + u[lane] * basis.origin_dx.x + v[lane] * basis.origin_dy.x;
      ray.org_y[lane] = basis.origin.y + u[lane] * basis.origin_dx.y + v[lane] * basis.origin_dy.y;
      ray.org_z[lane] = basis.origin.z + u[lane] * basis.origin_dx.z + v[lane] * basis.origin_dy.z;
    }
  }
  for (int lane = 0; lane < packet_size; ++lane) {
    ray.tfar[lane] = select_lane(active[lane], infinity, -infinity);
    packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
    packet.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
  }
}

}  // namespace pace::trace
