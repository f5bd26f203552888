#include "tile_tracer.h"

#include <emmintrin.h>

#include "aov_film.h"
#include "camera_packet.h"
#include "hit_instances.h"
#include "lane_math.h"
#include "packet_film.h"
#include "ray_packet.h"
#include "shading.h"
#include "surface.h"

namespace pace::trace {
namespace {

// One packet's pixels inside the tile: a rectangle from its top-left lane.
LaneMask active_lanes(int x0, int y0, TileRect tile) noexcept {
  if (x0 + packet_width <= tile.x1 && y0 + packet_height <= tile.y1) return all_lanes;
  LaneMask mask = 0;
  for (int lane = 0; lane < packet_size; ++lane) {
    if (x0 + lane_offsets.ix[lane] < tile.x1 && y0 + lane_offsets.iy[lane] < tile.y1) mask |= LaneMask{1} << lane;
  }
  return mask;
}

// The pixel centres of a packet's lanes, relative to its corner: one sample a pixel.
struct PixelCentres {
  float u[packet_size];
  float v[packet_size];
  constexpr PixelCentres() : u(), v() {
    for (int lane = 0; lane < packet_size; ++lane) {
      u[lane] = lane_offsets.x[lane] + 0.5f;
      v[lane] = lane_offsets.y[lane] + 0.5f;
    }
  }
};
constexpr PixelCentres pixel_centres;

constexpr ValidLanes every_lane(all_lanes);

// Embree's validity of a packet at the image's right or bottom edge, in `edge`: out of line, or
// the compiler computes it for every packet.
[[gnu::noinline]] const ValidLanes* edge_lanes_of(LaneMask active, ValidLanes& edge) noexcept {
  edge = ValidLanes(active);
  return &edge;
}

// The lanes whose ray hit something: four lanes a compare (SSE2).
LaneMask hit_lanes(const RayHitPacket& packet, LaneMask active) noexcept {
  const __m128i invalid = _mm_set1_epi32(static_cast<int>(RTC_INVALID_GEOMETRY_ID));
  LaneMask missed = 0;
  for (int lane0 = 0; lane0 < packet_size; lane0 += 4) {
    const __m128i geometry = _mm_load_si128(reinterpret_cast<const __m128i*>(&packet.hit.geomID[lane0]));
    missed |= static_cast<LaneMask>(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(geometry, invalid)))) << lane0;
  }
  return ~missed & active;
}

}  // namespace

RayCounts trace_tile(const FrameContext& frame, TileRect tile, image::Image& image) noexcept {
  RayCounts counts;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  const SamplePattern& pattern = *frame.samples;
  const int samples = pattern.count();
  const float inverse_samples = 1.0f / static_cast<float>(samples);
  const SurfaceDetail detail =
      frame.aovs != nullptr && needs_surface_geometry(*frame.aovs) ? SurfaceDetail::full : surface_detail_for(frame);
  const PacketCamera camera(frame.camera_rays, frame.perspective);
  const MissPixel miss_pixel(frame.background, frame.emission, samples, inverse_samples);
  // Every lane of every packet inside the tile is traced once a sample.
  counts.primary = static_cast<std::uint64_t>(samples) * static_cast<std::uint64_t>(tile.x1 - tile.x0) *
                   static_cast<std::uint64_t>(tile.y1 - tile.y0);

  alignas(64) RayHitPacket packet;
  prepare_camera_packet(packet, static_cast<float>(frame.camera_rays.near_t));
  if (frame.perspective) set_camera_origin(packet, camera);
  alignas(64) RayPacket shadow;
  prepare_shadow_packet(shadow);
  SurfacePacket surfaces;
  PacketRadiance radiance;
  PacketFilm film;
  PacketAovFilm aov_film;
  ValidLanes edge_lanes(0);  // a packet's at the image's right or bottom edge
  for (int y0 = tile.y0; y0 < tile.y1; y0 += packet_height) {
    for (int x0 = tile.x0; x0 < tile.x1; x0 += packet_width) {
      const LaneMask active = active_lanes(x0, y0, tile);
      const ValidLanes* valid = active == all_lanes ? &every_lane : edge_lanes_of(active, edge_lanes);
      const PacketBasis basis = packet_basis(camera, x0, y0);
      SamplePattern::Pixel pixels[packet_size];
      if (samples > 1 || frame.motion_blur) {
        for (int lane = 0; lane < packet_size; ++lane)
          pixels[lane] = pattern.pixel(x0 + lane_offsets.ix[lane], y0 + lane_offsets.iy[lane]);
      }
      // Samples before the first that hits anything are summed only when one does: a packet no
      // sample of which hits (most of a mostly empty frame) writes miss_pixel instead.
      int leading_misses = 0;
      bool film_started = false;
      for (int sample = 0; sample < samples; ++sample) {
        if (samples == 1) {
          generate_camera_rays(basis, frame.perspective, pixel_centres.u, pixel_centres.v, active, packet);
        } else {
          float u[packet_size], v[packet_size];
          for (int lane = 0; lane < packet_size; ++lane) {
            u[lane] = lane_offsets.x[lane] + pattern.offset_x(pixels[lane], sample);
            v[lane] = lane_offsets.y[lane] + pattern.offset_y(pixels[lane], sample);
          }
          generate_camera_rays(basis, frame.perspective, u, v, active, packet);
        }
        if (frame.motion_blur) {
          for (int lane = 0; lane < packet_size; ++lane) packet.ray.time[lane] = pattern.time(pixels[lane], sample);
        }
        check_packet(packet.ray, "camera");
        intersect(*valid, frame.scene, context, packet);

        const LaneMask hits = hit_lanes(packet, active);
        if (hits == 0 && frame.aovs == nullptr) {
          if (film_started) {
            film.add_background(frame.background, frame.emission, false);
          } else {
            ++leading_misses;
          }
          continue;
        }
        if (!film_started) {
          for (int miss = 0; miss < leading_misses; ++miss)
            film.add_background(frame.background, frame.emission, miss == 0);
          film_started = true;
        }
        if (hits != 0) name_hit_instances(frame, packet);
        read_surfaces(frame, packet, hits, detail, surfaces);
        counts.shadow += shade_packet(frame, surfaces, shadow, radiance);
        film.add(radiance, surfaces, sample == 0);
        if (frame.aovs != nullptr) aov_film.add(*frame.aovs, packet, surfaces, sample == 0);
      }
      if (film_started) {
        film.write(image, x0, y0, active, inverse_samples, static_cast<float>(samples));
      } else {
        miss_pixel.write(image, x0, y0, active);
      }
      if (frame.aovs != nullptr) aov_film.write(*frame.aovs, image, x0, y0, active, film.covered);
    }
  }
  return counts;
}

}  // namespace pace::trace
