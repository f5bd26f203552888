#include "crypto_film.h"

#include <bit>
#include <cstdint>

namespace pace::trace {

void PacketCryptoFilm::add(const LaneFloats& lane_ids, LaneMask hits, bool first) noexcept {
  if (first) {
    for (int lane = 0; lane < packet_size; ++lane) found[lane] = 0;
  }
  for (LaneMask left = hits; left != 0; left &= left - 1) {
    const int lane = std::countr_zero(left);
    const auto id = std::bit_cast<std::uint32_t>(lane_ids[lane]);
    int at = 0;
    while (at < found[lane] && std::bit_cast<std::uint32_t>(ids[lane][at]) != id) ++at;
    if (at == found[lane]) {
      if (at == max_ids) continue;
      ids[lane][at] = lane_ids[lane];
      counts[lane][at] = 0;
      ++found[lane];
    }
    ++counts[lane][at];
  }
}

namespace {

// Whether the object at `a` ranks before the one at `b`: higher coverage first; equal coverage by
// the ID's bits, so the order never depends on which object a pixel's samples met first.
bool ranks_before(const PacketCryptoFilm& film, int lane, int a, int b) noexcept {
  if (film.counts[lane][a] != film.counts[lane][b]) return film.counts[lane][a] > film.counts[lane][b];
  return std::bit_cast<std::uint32_t>(film.ids[lane][a]) < std::bit_cast<std::uint32_t>(film.ids[lane][b]);
}

}  // namespace

void PacketCryptoFilm::write_ranked(int lane, int samples, float* target) const noexcept {
  const int count = found[lane];
  // At most max_ids objects, mostly two: an insertion sort (the order is total, so any sort gives
  // the same ranks).
  int order[max_ids];
  for (int i = 0; i < count; ++i) {
    int at = i;
    for (; at > 0 && ranks_before(*this, lane, i, order[at - 1]); --at) order[at] = order[at - 1];
    order[at] = i;
  }
  for (int rank = 0; rank < image::cryptomatte_ranks; ++rank) {
    const bool filled = rank < count;
    target[2 * rank] = filled ? ids[lane][order[rank]] : 0.0f;
    target[2 * rank + 1] = filled ? static_cast<float>(counts[lane][order[rank]]) / static_cast<float>(samples) : 0.0f;
  }
}

}  // namespace pace::trace
