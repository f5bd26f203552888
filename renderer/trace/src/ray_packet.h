#pragma once
// Ray packets: a packet_width x packet_height block of pixels traced as one coherent Embree packet.
// Every lane of a packet holds a well-formed ray: Embree's AVX2 kernels trace a 16-wide packet as
// two 8-wide halves and read tnear/tfar (and more) of every lane, masked or not, and Debian's
// build asserts tnear >= 0 on them; so an inactive lane holds an empty segment, never
// uninitialised floats. check_packet() verifies it (every packet, in sanitizer builds).

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include <embree3/rtcore.h>

namespace pace::trace {

// Pixels per packet: 4 x 4 lanes for rtcIntersect16, chosen by measurement over 8 x 2 and 4 x 2
// (rtcIntersect8) packets (bench/README.md).
inline constexpr int packet_width = 4;
inline constexpr int packet_height = 4;
inline constexpr int packet_size = packet_width * packet_height;
static_assert(packet_size == 16, "the packet types below are Embree's 16-wide ones");
using RayPacket = RTCRay16;
using RayHitPacket = RTCRayHit16;
using LaneMask = std::uint32_t;  // bit i: lane i

inline constexpr int lane_on = -1;  // Embree's validity mask: -1 active, 0 inactive
inline constexpr float infinity = std::numeric_limits<float>::infinity();
inline constexpr LaneMask all_lanes = (LaneMask{1} << packet_size) - 1;

// How many lanes `mask` holds (std::popcount needs POPCNT, which the baseline x86-64 lacks).
constexpr int lane_count(LaneMask mask) noexcept {
  int count = 0;
  for (int i = 0; i < packet_size; ++i) count += static_cast<int>((mask >> i) & 1u);
  return count;
}

// Embree's validity array for the lanes in `mask`.
struct alignas(64) ValidLanes {
  int lane[packet_size];
  constexpr explicit ValidLanes(LaneMask mask) noexcept : lane() {
    for (int i = 0; i < packet_size; ++i) lane[i] = (mask >> i) & 1u ? lane_on : 0;
  }
};

inline void intersect(const ValidLanes& valid, RTCScene scene, RTCIntersectContext& context,
                      RayHitPacket& packet) noexcept {
  rtcIntersect16(valid.lane, scene, &context, &packet);
}

inline void occluded(const ValidLanes& valid, RTCScene scene, RTCIntersectContext& context,
                     RayPacket& packet) noexcept {
  rtcOccluded16(valid.lane, scene, &context, &packet);
}

// Gives lane `lane` an empty segment (tnear 0 > tfar -inf) on a finite ray.
inline void disable_lane(RayPacket& ray, int lane) noexcept {
  ray.org_x[lane] = ray.org_y[lane] = ray.org_z[lane] = 0.0f;
  ray.dir_x[lane] = ray.dir_y[lane] = 0.0f;
  ray.dir_z[lane] = 1.0f;
  ray.tnear[lane] = 0.0f;
  ray.tfar[lane] = -infinity;
  ray.time[lane] = 0.0f;
  ray.mask[lane] = 0;
  ray.id[lane] = static_cast<unsigned>(lane);
  ray.flags[lane] = 0;
}

// The lanes of `ray` that break the rule above: a non-finite origin or direction, or a tnear that
// is not finite and >= 0, or a NaN tfar. 0 when every lane is well formed.
inline LaneMask malformed_lanes(const RayPacket& ray) noexcept {
  LaneMask bad = 0;
  for (int i = 0; i < packet_size; ++i) {
    const float values[] = {ray.org_x[i], ray.org_y[i], ray.org_z[i], ray.dir_x[i], ray.dir_y[i], ray.dir_z[i]};
    bool ok = ray.tnear[i] >= 0.0f && std::isfinite(ray.tnear[i]) && !std::isnan(ray.tfar[i]) && ray.time[i] >= 0.0f &&
              ray.time[i] <= 1.0f;
    for (const float v : values) ok = ok && std::isfinite(v);
    if (!ok) bad |= LaneMask{1} << i;
  }
  return bad;
}

// In builds with PACE_CHECK_PACKETS (the sanitizer build): poison_packet() fills a packet with NaN
// before its lanes are set, and check_packet() aborts, naming the lanes, if any is malformed when
// it is about to be traced. Elsewhere both do nothing.
inline void poison_packet([[maybe_unused]] RayPacket& ray) noexcept {
#ifdef PACE_CHECK_PACKETS
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < packet_size; ++i) {
    ray.org_x[i] = ray.org_y[i] = ray.org_z[i] = ray.dir_x[i] = ray.dir_y[i] = ray.dir_z[i] = nan;
    ray.tnear[i] = ray.tfar[i] = ray.time[i] = nan;
  }
#endif
}

inline void check_packet([[maybe_unused]] const RayPacket& ray, [[maybe_unused]] const char* where) noexcept {
#ifdef PACE_CHECK_PACKETS
  if (const LaneMask bad = malformed_lanes(ray); bad != 0) {
    std::fprintf(stderr, "pace: %s packet has malformed lanes (mask 0x%04x)\n", where, static_cast<unsigned>(bad));
    std::abort();
  }
#endif
}

}  // namespace pace::trace
