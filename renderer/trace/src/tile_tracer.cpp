#include "tile_tracer.h"

#include <cstring>

#include "aov_film.h"
#include "camera_packet.h"
#include "hit_instances.h"
#include "lane_math.h"
#include "ray_packet.h"
#include "shading.h"
#include "surface.h"

namespace pace::trace {
namespace {

// One packet's pixels inside the tile.
LaneMask active_lanes(int x0, int y0, TileRect tile) noexcept {
  LaneMask mask = 0;
  for (int lane = 0; lane < packet_size; ++lane) {
    if (x0 + lane_offsets.ix[lane] < tile.x1 && y0 + lane_offsets.iy[lane] < tile.y1) mask |= LaneMask{1} << lane;
  }
  return mask;
}

// Sums over one packet's samples, per pixel: written to the image once, after the last sample.
struct alignas(64) PacketFilm {
  PacketRadiance sum;
  int covered[packet_size];  // samples that hit geometry

  // The first sample starts the sums: no zeroing of the film per packet.
  void add(const PacketRadiance& radiance, const SurfacePacket& surfaces, bool first) noexcept {
    for (int i = 0; i < packet_size; ++i) {
      sum.r[i] = first ? radiance.r[i] : sum.r[i] + radiance.r[i];
      sum.g[i] = first ? radiance.g[i] : sum.g[i] + radiance.g[i];
      sum.b[i] = first ? radiance.b[i] : sum.b[i] + radiance.b[i];
      covered[i] = first ? -surfaces.hit[i] : covered[i] - surfaces.hit[i];
    }
  }

  // A sample every lane of which missed, without reading surfaces or shading them: each lane's
  // radiance is what shade_packet() gives a miss (the background, plus a miss's zero emission when
  // the frame has emission, which turns a -0 background into +0), so the sums are bit-identical.
  void add_background(glm::vec3 background, bool emission, bool first) noexcept {
    const float zero = 0.0f;  // a miss's emission
    const float r = emission ? background.r + zero : background.r;
    const float g = emission ? background.g + zero : background.g;
    const float b = emission ? background.b + zero : background.b;
    for (int i = 0; i < packet_size; ++i) {
      sum.r[i] = first ? r : sum.r[i] + r;
      sum.g[i] = first ? g : sum.g[i] + g;
      sum.b[i] = first ? b : sum.b[i] + b;
      covered[i] = first ? 0 : covered[i];
    }
  }

  // Mean radiance and coverage of each pixel of the packet, into the image: one write per pixel.
  void write(image::Image& image, int x0, int y0, LaneMask active, float inverse_samples,
             float samples) const noexcept {
    alignas(64) float pixels[packet_size][image::Image::channels];
    for (int i = 0; i < packet_size; ++i) {
      pixels[i][0] = sum.r[i] * inverse_samples;
      pixels[i][1] = sum.g[i] * inverse_samples;
      pixels[i][2] = sum.b[i] * inverse_samples;
      pixels[i][3] = static_cast<float>(covered[i]) / samples;
    }
    for (int row = 0; row < packet_height; ++row) {
      const int lane0 = row * packet_width;
      if (((active >> lane0) & 1u) == 0) break;  // rows past the tile are inactive
      float* target = &image.rgba[image.offset(x0, y0 + row)];
      if (((active >> (lane0 + packet_width - 1)) & 1u) != 0) {  // the whole row
        std::memcpy(target, pixels[lane0], sizeof(float) * image::Image::channels * packet_width);
      } else {
        for (int lane = lane0; lane < lane0 + packet_width && ((active >> lane) & 1u); ++lane)
          std::memcpy(target + image::Image::channels * (lane - lane0), pixels[lane],
                      sizeof(float) * image::Image::channels);
      }
    }
  }
};

// The lanes whose ray hit something.
LaneMask hit_lanes(const RayHitPacket& packet, LaneMask active) noexcept {
  LaneMask hits = 0;
  for (int lane = 0; lane < packet_size; ++lane)
    hits |= static_cast<LaneMask>(packet.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID) << lane;
  return hits & active;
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

  alignas(64) RayHitPacket packet;
  prepare_camera_packet(packet, static_cast<float>(frame.camera_rays.near_t));
  alignas(64) RayPacket shadow;
  prepare_shadow_packet(shadow);
  SurfacePacket surfaces;
  PacketRadiance radiance;
  PacketFilm film;
  PacketAovFilm aov_film;
  for (int y0 = tile.y0; y0 < tile.y1; y0 += packet_height) {
    for (int x0 = tile.x0; x0 < tile.x1; x0 += packet_width) {
      const LaneMask active = active_lanes(x0, y0, tile);
      LaneBits active_bits[packet_size];
      for (int lane = 0; lane < packet_size; ++lane) active_bits[lane] = lane_bits((active >> lane) & 1u);
      const PacketBasis basis = packet_basis(frame.camera_rays, x0, y0);
      SamplePattern::Pixel pixels[packet_size];
      if (samples > 1 || frame.motion_blur) {
        for (int lane = 0; lane < packet_size; ++lane)
          pixels[lane] = pattern.pixel(x0 + lane_offsets.ix[lane], y0 + lane_offsets.iy[lane]);
      }
      for (int sample = 0; sample < samples; ++sample) {
        float u[packet_size], v[packet_size];
        if (samples == 1) {  // the pixel centre
          for (int lane = 0; lane < packet_size; ++lane) {
            u[lane] = lane_offsets.x[lane] + 0.5f;
            v[lane] = lane_offsets.y[lane] + 0.5f;
          }
        } else {
          for (int lane = 0; lane < packet_size; ++lane) {
            u[lane] = lane_offsets.x[lane] + pattern.offset_x(pixels[lane], sample);
            v[lane] = lane_offsets.y[lane] + pattern.offset_y(pixels[lane], sample);
          }
        }
        generate_camera_rays(basis, frame.perspective, u, v, active_bits, packet);
        if (frame.motion_blur) {
          for (int lane = 0; lane < packet_size; ++lane) packet.ray.time[lane] = pattern.time(pixels[lane], sample);
        }
        check_packet(packet.ray, "camera");
        intersect(ValidLanes(active), frame.scene, context, packet);
        name_hit_instances(frame, packet);
        counts.primary += static_cast<std::uint64_t>(lane_count(active));

        const LaneMask hits = hit_lanes(packet, active);
        if (hits == 0 && frame.aovs == nullptr) {  // most packets of a mostly empty frame
          film.add_background(frame.background, frame.emission, sample == 0);
          continue;
        }
        read_surfaces(frame, packet, hits, detail, surfaces);
        counts.shadow += shade_packet(frame, surfaces, shadow, radiance);
        film.add(radiance, surfaces, sample == 0);
        if (frame.aovs != nullptr) aov_film.add(*frame.aovs, packet, surfaces, sample == 0);
      }
      film.write(image, x0, y0, active, inverse_samples, static_cast<float>(samples));
      if (frame.aovs != nullptr) aov_film.write(*frame.aovs, image, x0, y0, active, film.covered);
    }
  }
  return counts;
}

}  // namespace pace::trace
