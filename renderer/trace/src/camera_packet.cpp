#include "camera_packet.h"

namespace pace::trace {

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

void empty_inactive_lanes(LaneMask active, RayPacket& ray) noexcept {
  for (int lane = 0; lane < packet_size; ++lane)
    ray.tfar[lane] = select_lane(lane_bits((active >> lane) & 1u), infinity, -infinity);
}

void set_camera_origin(RayHitPacket& packet, const PacketCamera& camera) noexcept {
  const glm::vec3 origin = packet_basis(camera, 0, 0).origin;
  for (int lane = 0; lane < packet_size; ++lane) {
    packet.ray.org_x[lane] = origin.x;
    packet.ray.org_y[lane] = origin.y;
    packet.ray.org_z[lane] = origin.z;
  }
}

}  // namespace pace::trace
