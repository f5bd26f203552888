#include "pace/image/srgb.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace pace::image {
namespace {

// The encoded value of linear v in [0, 1], in double: the reference for the table.
double encode_exactly(double v) noexcept { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055; }

// Float bit patterns of [0, 1] grouped by their top bits; no bucket holds more than one code
// boundary (the closest two boundaries, near 1, are ~0.009 apart, a bucket there ~0.001 wide).
constexpr int bucket_shift = 14;
constexpr std::uint32_t one_bits = 0x3F800000u;  // std::bit_cast<std::uint32_t>(1.0f)

struct Srgb8Table {
  // lowest[k]: the smallest float whose code is k + 1 (+inf for k = 255).
  std::array<float, 256> lowest{};
  // first[b]: the code of the first float of bucket b.
  std::vector<std::uint8_t> first;

  Srgb8Table() {
    for (int k = 0; k < 255; ++k) {
      // Code k + 1 starts where 255 * encode(v) reaches k + 0.5: the smallest float bit pattern
      // there, by bisection over the patterns of [0, 1] (they are ordered like the floats).
      const double target = (k + 0.5) / 255.0;
      std::uint32_t below = 0, above = one_bits;  // encode(below) < target <= encode(above)
      while (above - below > 1) {
        const std::uint32_t middle = below + (above - below) / 2;
        (encode_exactly(std::bit_cast<float>(middle)) >= target ? above : below) = middle;
      }
      lowest[static_cast<std::size_t>(k)] = std::bit_cast<float>(above);
    }
    lowest[255] = std::numeric_limits<float>::infinity();
    first.resize((one_bits >> bucket_shift) + 1);
    int code = 0;
    for (std::size_t b = 0; b < first.size(); ++b) {
      const float start = std::bit_cast<float>(static_cast<std::uint32_t>(b << bucket_shift));
      while (start >= lowest[static_cast<std::size_t>(code)]) ++code;
      first[b] = static_cast<std::uint8_t>(code);
    }
  }
};

const Srgb8Table& srgb8_table() {
  static const Srgb8Table table;
  return table;
}

}  // namespace

std::uint8_t encode_srgb8(float linear) noexcept {
  const float v = linear > 0.0f ? (linear < 1.0f ? linear : 1.0f) : 0.0f;  // NaN and -0 to +0
  const Srgb8Table& table = srgb8_table();
  const std::uint8_t code = table.first[std::bit_cast<std::uint32_t>(v) >> bucket_shift];
  return static_cast<std::uint8_t>(code + (v >= table.lowest[code] ? 1 : 0));
}

}  // namespace pace::image
