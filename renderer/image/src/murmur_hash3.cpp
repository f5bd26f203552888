#include "pace/image/murmur_hash3.h"

#include <cstring>

namespace pace::image {
namespace {

constexpr std::uint32_t rotate_left(std::uint32_t x, int r) noexcept { return (x << r) | (x >> (32 - r)); }

// The block mix both the body and the tail apply.
constexpr std::uint32_t mix_block(std::uint32_t k) noexcept {
  k *= 0xcc9e2d51u;
  k = rotate_left(k, 15);
  return k * 0x1b873593u;
}

}  // namespace

std::uint32_t murmur_hash3_32(std::string_view bytes, std::uint32_t seed) noexcept {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t length = bytes.size();
  const std::size_t blocks = length / 4;
  std::uint32_t h = seed;
  for (std::size_t i = 0; i < blocks; ++i) {
    // Little-endian blocks, whatever the machine.
    const std::uint32_t k = static_cast<std::uint32_t>(data[4 * i]) | static_cast<std::uint32_t>(data[4 * i + 1]) << 8 |
                            static_cast<std::uint32_t>(data[4 * i + 2]) << 16 |
                            static_cast<std::uint32_t>(data[4 * i + 3]) << 24;
    h ^= mix_block(k);
    h = rotate_left(h, 13);
    h = h * 5 + 0xe6546b64u;
  }
  const unsigned char* tail = data + 4 * blocks;
  std::uint32_t k = 0;
  switch (length & 3u) {
    case 3: k ^= static_cast<std::uint32_t>(tail[2]) << 16; [[fallthrough]];
    case 2: k ^= static_cast<std::uint32_t>(tail[1]) << 8; [[fallthrough]];
    case 1: k ^= tail[0]; h ^= mix_block(k);
  }
  h ^= static_cast<std::uint32_t>(length);
  h ^= h >> 16;
  h *= 0x85ebca6bu;
  h ^= h >> 13;
  h *= 0xc2b2ae35u;
  h ^= h >> 16;
  return h;
}

}  // namespace pace::image
