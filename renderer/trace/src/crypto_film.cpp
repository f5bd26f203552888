#include "crypto_film.h"

#include <algorithm>
#include <bit>
#include <cstdint>

#include "pace/image/cryptomatte.h"

namespace pace::trace {

void PacketCryptoFilm::add(const LaneFloats& lane_ids, LaneMask hits, bool first) noexcept {
  for (int lane = 0; lane < packet_size; ++lane) {
    if (first) found[lane] = 0;
    if (!((hits >> lane) & 1u)) continue;
    const float id = lane_ids[lane];
    int at = 0;
    while (at < found[lane] && std::bit_cast<std::uint32_t>(ids[lane][at]) != std::bit_cast<std::uint32_t>(id)) ++at;
    if (at == found[lane]) {
      if (at == max_ids) continue;
      ids[lane][at] = id;
      counts[lane][at] = 0;
      ++found[lane];
    }
    ++counts[lane][at];
  }
}

void PacketCryptoFilm::write(int lane, int samples, float* target) const noexcept {
  int order[max_ids];
  for (int i = 0; i < found[lane]; ++i) order[i] = i;
  // Highest coverage first; equal coverage by the ID's bits, so the order never depends on which
  // object a pixel's samples met first.
  std::sort(order, order + found[lane], [&](int a, int b) {
    if (counts[lane][a] != counts[lane][b]) return counts[lane][a] > counts[lane][b];
    return std::bit_cast<std::uint32_t>(ids[lane][a]) < std::bit_cast<std::uint32_t>(ids[lane][b]);
  });
  for (int rank = 0; rank < image::cryptomatte_ranks; ++rank) {
    const bool filled = rank < found[lane];
    target[2 * rank] = filled ? ids[lane][order[rank]] : 0.0f;
    target[2 * rank + 1] = filled ? static_cast<float>(counts[lane][order[rank]]) / static_cast<float>(samples) : 0.0f;
  }
}

}  // namespace pace::trace
