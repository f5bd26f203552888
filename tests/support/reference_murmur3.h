#pragma once
// Cryptomatte's hash and ID written anew for tests, from their published descriptions and not from
// pace's code: MurmurHash3_x86_32 (checked on its published vectors in tests/image/test_cryptomatte.cpp)
// and the specification's uint32_to_float32.

#include <bit>
#include <cstdint>
#include <string>

namespace pace::test {

// MurmurHash3_x86_32, written anew: 4-byte little-endian blocks mixed into h, the 1 to 3 tail
// bytes mixed once, then the length and the final avalanche.
inline std::uint32_t reference_murmur3(const std::string& key, std::uint32_t seed) {
  const auto rotl = [](std::uint32_t x, unsigned r) { return (x << r) | (x >> (32u - r)); };
  const auto scramble = [&](std::uint32_t k) { return rotl(k * 0xcc9e2d51u, 15) * 0x1b873593u; };
  std::uint32_t h = seed;
  std::size_t i = 0;
  for (; i + 4 <= key.size(); i += 4) {
    std::uint32_t k = 0;
    for (int b = 3; b >= 0; --b) k = (k << 8) | static_cast<unsigned char>(key[i + static_cast<std::size_t>(b)]);
    h = rotl(h ^ scramble(k), 13) * 5 + 0xe6546b64u;
  }
  if (i < key.size()) {
    std::uint32_t k = 0;
    for (std::size_t b = key.size(); b-- > i;) k = (k << 8) | static_cast<unsigned char>(key[b]);
    h ^= scramble(k);
  }
  h ^= static_cast<std::uint32_t>(key.size());
  h = (h ^ (h >> 16)) * 0x85ebca6bu;
  h = (h ^ (h >> 13)) * 0xc2b2ae35u;
  return h ^ (h >> 16);
}

// uint32_to_float32 as the specification writes it: mantissa and sign kept, the exponent clamped to
// 1..254, the bits read as a float.
inline float reference_cryptomatte_id(const std::string& name) {
  const std::uint32_t hash = reference_murmur3(name, 0);
  std::uint32_t exponent = (hash >> 23) & 255u;
  exponent = exponent < 1u ? 1u : exponent > 254u ? 254u : exponent;
  return std::bit_cast<float>((hash & 0x80000000u) | (exponent << 23) | (hash & 0x007fffffu));
}

}  // namespace pace::test
