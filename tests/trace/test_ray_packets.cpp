// Ray packets as the tracer builds them: every lane well formed, inactive lanes an empty segment
// (Embree's AVX2 kernels read every lane; Debian's build asserts tnear >= 0 on them), active
// lanes through their pixels. The sanitizer build also checks every packet the renderer traces
// (PACE_CHECK_PACKETS), including the partial packets at tile edges of the odd-sized renders in
// test_render_determinism.cpp.
#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "camera_packet.h"
#include "pace/world/camera.h"
#include "ray_packet.h"

using namespace pace::world;
using namespace pace::trace;

namespace {

void fill_with_nan(RayHitPacket& packet) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < packet_size; ++i) {
    packet.ray.org_x[i] = packet.ray.org_y[i] = packet.ray.org_z[i] = nan;
    packet.ray.dir_x[i] = packet.ray.dir_y[i] = packet.ray.dir_z[i] = nan;
    packet.ray.tnear[i] = packet.ray.tfar[i] = packet.ray.time[i] = nan;
  }
}

}  // namespace

TEST_CASE("malformed_lanes finds NaN lanes and accepts disabled ones", "[packets]") {
  alignas(64) RayHitPacket packet;
  fill_with_nan(packet);
  CHECK(malformed_lanes(packet.ray) == all_lanes);
  for (int lane = 0; lane < packet_size; ++lane) disable_lane(packet.ray, lane);
  CHECK(malformed_lanes(packet.ray) == 0);
  packet.ray.tnear[5] = -1.0f;  // what Debian's Embree asserts against
  CHECK(malformed_lanes(packet.ray) == LaneMask{1} << 5);
}

TEST_CASE("camera packets at a tile edge: inactive lanes are empty segments, active lanes hit their pixels",
          "[packets]") {
  for (const auto projection : {CameraPose::Projection::perspective, CameraPose::Projection::orthographic}) {
    CameraPose pose;
    pose.projection = projection;
    pose.position = {1, 2, 6};
    pose.look_at = {0.5, 0, 0};
    pose.view_height = 3;
    const Camera camera(pose, 97, 61);
    // The packet at (96, 60), the bottom-right corner of a 97 x 61 image: only lane 0 is inside.
    const int x0 = 96, y0 = 60;
    const LaneMask active = 1;
    float u[packet_size], v[packet_size];
    for (int lane = 0; lane < packet_size; ++lane) {
      u[lane] = lane_offsets.x[lane] + 0.25f;
      v[lane] = lane_offsets.y[lane] + 0.75f;
    }
    alignas(64) RayHitPacket packet;
    fill_with_nan(packet);  // what an uninitialised packet may hold
    const bool perspective = projection == CameraPose::Projection::perspective;
    const PacketCamera packet_camera(camera.ray_basis(), perspective);
    prepare_camera_packet(packet, 0.0f);
    if (perspective) set_camera_origin(packet, packet_camera);
    generate_camera_rays(packet_basis(packet_camera, x0, y0), perspective, u, v, active, packet);
    CHECK(malformed_lanes(packet.ray) == 0);
    for (int lane = 1; lane < packet_size; ++lane) {
      INFO("lane " << lane);
      CHECK(packet.ray.tnear[lane] == 0.0f);
      CHECK(packet.ray.tfar[lane] < packet.ray.tnear[lane]);  // empty
      CHECK(packet.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID);
    }
    // Lane 0 goes through pixel position (96.25, 60.75), as Camera::ray says.
    const Ray expected = camera.ray(96.25, 60.75);
    const glm::dvec3 direction =
        glm::normalize(glm::dvec3(packet.ray.dir_x[0], packet.ray.dir_y[0], packet.ray.dir_z[0]));
    CHECK(glm::length(direction - expected.direction) < 1e-6);
    CHECK(glm::length(glm::dvec3(packet.ray.org_x[0], packet.ray.org_y[0], packet.ray.org_z[0]) - expected.origin) <
          1e-5);
    CHECK(std::isinf(packet.ray.tfar[0]));
    CHECK(packet.ray.tfar[0] > 0.0f);
  }
}
