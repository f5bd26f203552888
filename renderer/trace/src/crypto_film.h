#pragma once
// Cryptomatte's ranking filter for one packet: each pixel's samples counted per object ID, then
// the IDs ranked by coverage (the share of all the pixel's samples, so a pixel's coverages sum to
// its alpha) and written as (ID, coverage) pairs, highest first (pace/image/cryptomatte.h).

#include "pace/image/cryptomatte.h"
#include "ray_packet.h"
#include "surface.h"

namespace pace::trace {

struct PacketCryptoFilm {
  // Distinct objects counted per pixel; more are dropped (their coverage lost), which a preview's
  // pixels never reach: 6 are written.
  static constexpr int max_ids = 16;
  float ids[packet_size][max_ids];
  int counts[packet_size][max_ids];
  int found[packet_size];

  // One sample of every lane in `hits`, of the object (or material) whose ID `lane_ids` holds;
  // other lanes' samples are counted in no matte.
  void add(const LaneFloats& lane_ids, LaneMask hits, bool first) noexcept;
  // Lane `lane`'s ranks into target[0 .. 2 * cryptomatte_ranks): ID, coverage, ID, coverage, ...;
  // ranks without an object hold ID 0 and coverage 0. Inline for most pixels (the background or
  // inside one object: nothing to rank), where the call itself (saving and restoring registers)
  // was a quarter of the time.
  void write(int lane, int samples, float* target) const noexcept {
    const int count = found[lane];
    if (count > 1) {
      write_ranked(lane, samples, target);
      return;
    }
    for (int i = 0; i < 2 * image::cryptomatte_ranks; ++i) target[i] = 0.0f;
    if (count == 1) {
      target[0] = ids[lane][0];
      target[1] = static_cast<float>(counts[lane][0]) / static_cast<float>(samples);
    }
  }

 private:
  // write() of a lane that met two objects or more.
  void write_ranked(int lane, int samples, float* target) const noexcept;
};

}  // namespace pace::trace
