#pragma once
// A packet's beauty film: per pixel, the sums over its samples, written into the image once after
// the last sample; and the pixel of a packet none of whose samples hit anything, stored without
// sums. The stores interleave four lanes' R, G, B and coverage in SSE2 registers (x86-64's
// baseline): one 16-byte store per pixel instead of four scalar ones and a copy.

#include <emmintrin.h>

#include <glm/glm.hpp>

#include "pace/image/image.h"
#include "ray_packet.h"
#include "shading.h"
#include "surface.h"

namespace pace::trace {

// Lanes of one packet row (4 pixels) into the image row at `target`: all of them when the row is
// whole, else the first `lanes`.
inline void store_packet_row(float* target, __m128 p0, __m128 p1, __m128 p2, __m128 p3, int lanes) noexcept {
  static_assert(packet_width == 4 && image::Image::channels == 4, "one SSE register per pixel, four a row");
  _mm_storeu_ps(target, p0);
  if (lanes > 1) _mm_storeu_ps(target + 4, p1);
  if (lanes > 2) _mm_storeu_ps(target + 8, p2);
  if (lanes > 3) _mm_storeu_ps(target + 12, p3);
}

// The active lanes of a packet (a tile clips it to a rectangle from its top-left lane): how many
// rows, and how many lanes of each row.
struct PacketExtent {
  int rows;
  int lanes;
  explicit PacketExtent(LaneMask active) noexcept : rows(packet_height), lanes(packet_width) {
    if (active == all_lanes) return;
    rows = lanes = 0;
    for (int row = 0; row < packet_height && ((active >> (row * packet_width)) & 1u); ++row) ++rows;
    for (int lane = 0; lane < packet_width && ((active >> lane) & 1u); ++lane) ++lanes;
  }
};

// What shade_packet() gives a lane that missed: the background, plus a miss's zero emission when
// the frame has emission (which turns a -0 background into +0).
inline glm::vec3 miss_radiance(glm::vec3 background, bool emission) noexcept {
  const float zero = 0.0f;  // a miss's emission
  return emission ? glm::vec3(background.r + zero, background.g + zero, background.b + zero) : background;
}

struct alignas(64) PacketFilm {
  PacketRadiance sum;
  alignas(16) int covered[packet_size];  // samples that hit geometry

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
  // radiance is miss_radiance(), so the sums are bit-identical.
  void add_background(glm::vec3 background, bool emission, bool first) noexcept {
    const glm::vec3 miss = miss_radiance(background, emission);
    const float r = miss.r, g = miss.g, b = miss.b;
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
    const PacketExtent extent(active);
    const __m128 scale = _mm_set1_ps(inverse_samples), count = _mm_set1_ps(samples);
    for (int row = 0; row < extent.rows; ++row) {
      const int lane0 = row * packet_width;
      __m128 p0 = _mm_mul_ps(_mm_load_ps(&sum.r[lane0]), scale);
      __m128 p1 = _mm_mul_ps(_mm_load_ps(&sum.g[lane0]), scale);
      __m128 p2 = _mm_mul_ps(_mm_load_ps(&sum.b[lane0]), scale);
      __m128 p3 = _mm_div_ps(_mm_cvtepi32_ps(_mm_load_si128(reinterpret_cast<const __m128i*>(&covered[lane0]))), count);
      _MM_TRANSPOSE4_PS(p0, p1, p2, p3);  // four channels of four lanes -> four pixels
      store_packet_row(&image.rgba[image.offset(x0, y0 + row)], p0, p1, p2, p3, extent.lanes);
    }
  }
};

// What PacketFilm writes for a pixel every sample of which missed (add_background() at each
// sample, then write()): the background summed as add_background() sums it, times
// inverse_samples, coverage 0 / samples; bit for bit, so such packets skip the sums.
struct MissPixel {
  __m128 rgba;
  MissPixel(glm::vec3 background, bool emission, int samples, float inverse_samples) noexcept {
    const glm::vec3 miss = miss_radiance(background, emission);
    const float r = miss.r, g = miss.g, b = miss.b;
    float sr = r, sg = g, sb = b;
    for (int sample = 1; sample < samples; ++sample) sr += r, sg += g, sb += b;
    rgba = _mm_setr_ps(sr * inverse_samples, sg * inverse_samples, sb * inverse_samples,
                       static_cast<float>(0) / static_cast<float>(samples));
  }

  void write(image::Image& image, int x0, int y0, LaneMask active) const noexcept {
    const PacketExtent extent(active);
    for (int row = 0; row < extent.rows; ++row)
      store_packet_row(&image.rgba[image.offset(x0, y0 + row)], rgba, rgba, rgba, rgba, extent.lanes);
  }
};

}  // namespace pace::trace
