// 8-bit sRGB codes against the IEC 61966-2-1 formula evaluated here in double: the code nearest to
// 255 * encode(v), everywhere in [0, 1] and on both sides of every boundary between codes.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

#include "pace/image/srgb.h"

using pace::image::encode_srgb8;

namespace {

double encode(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055; }
double decode(double e) { return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4); }
int reference_code(float v) { return static_cast<int>(std::floor(255.0 * encode(v) + 0.5)); }

}  // namespace

TEST_CASE("encode_srgb8 gives the nearest code of the exact transfer function across [0, 1]", "[srgb]") {
  int mismatches = 0;
  // Every 512th float bit pattern between 0 and 1: about two million values, denormals included.
  for (std::uint32_t bits = 0; bits <= std::bit_cast<std::uint32_t>(1.0f); bits += 512) {
    const float v = std::bit_cast<float>(bits);
    if (encode_srgb8(v) != reference_code(v)) ++mismatches;
  }
  CHECK(mismatches == 0);
}

TEST_CASE("encode_srgb8 switches codes exactly at the boundaries", "[srgb]") {
  for (int k = 0; k < 255; ++k) {
    // Code k + 1 begins where 255 * encode(v) = k + 0.5.
    const float boundary = static_cast<float>(decode((k + 0.5) / 255.0));
    float v = boundary;
    for (int step = 0; step < 4; ++step) v = std::nextafter(v, 0.0f);
    for (int step = 0; step < 9; ++step, v = std::nextafter(v, 1.0f)) {
      INFO("code boundary " << k << ", v = " << v);
      CHECK(encode_srgb8(v) == reference_code(v));
    }
  }
}

TEST_CASE("encode_srgb8 clamps, and takes NaN as 0", "[srgb]") {
  CHECK(encode_srgb8(std::numeric_limits<float>::quiet_NaN()) == 0);
  CHECK(encode_srgb8(-0.0f) == 0);
  CHECK(encode_srgb8(-1.0f) == 0);
  CHECK(encode_srgb8(-std::numeric_limits<float>::infinity()) == 0);
  CHECK(encode_srgb8(1.0f) == 255);
  CHECK(encode_srgb8(1.5f) == 255);
  CHECK(encode_srgb8(std::numeric_limits<float>::infinity()) == 255);
  CHECK(encode_srgb8(0.5f) == 188);  // 255 * (1.055 * 0.5^(1/2.4) - 0.055) = 187.52
}

TEST_CASE("encode_srgb8 equals the formula's nearest code on every float bit pattern of [0, 1]", "[srgb]") {
  // The formula is monotonic, so its code changes at 255 thresholds: found here by bisection over
  // the bit patterns (ordered like the floats they hold) with the reference formula alone, each
  // checked to flip the reference code by exactly one. Then every one of the 1,065,353,217
  // patterns from +0 to 1 is compared with the code that the thresholds below it give.
  constexpr std::uint32_t one = 0x3F800000u;  // 1.0f
  std::vector<std::uint32_t> thresholds;      // thresholds[k]: the first pattern whose code is k + 1
  for (int k = 0; k < 255; ++k) {
    std::uint32_t below = 0, above = one;  // reference_code(below) <= k < reference_code(above)
    while (above - below > 1) {
      const std::uint32_t middle = below + (above - below) / 2;
      (reference_code(std::bit_cast<float>(middle)) > k ? above : below) = middle;
    }
    REQUIRE(reference_code(std::bit_cast<float>(above - 1)) == k);
    REQUIRE(reference_code(std::bit_cast<float>(above)) == k + 1);
    thresholds.push_back(above);
  }
  thresholds.push_back(one + 1);  // past the last pattern: code 255 runs to 1.0f
  std::uint64_t mismatches = 0;
  std::uint32_t first_mismatch = 0;
  std::uint32_t code = 0;
  for (std::uint32_t bits = 0; bits <= one; ++bits) {
    while (bits >= thresholds[code]) ++code;
    if (encode_srgb8(std::bit_cast<float>(bits)) != code) {
      if (mismatches++ == 0) first_mismatch = bits;
    }
  }
  INFO("first mismatch at bit pattern " << first_mismatch);
  CHECK(mismatches == 0);
}

TEST_CASE("encode_srgb8 gives 0 to every negative and NaN pattern and 255 above 1, at every class's edges", "[srgb]") {
  // Each class of float outside [+0, 1]: its first and last patterns and a sweep between.
  struct Range {
    std::uint32_t first, last;
    int code;
  };
  const Range ranges[] = {
      {0x3F800001u, 0x7F7FFFFFu, 255},  // above 1 to the largest finite
      {0x7F800000u, 0x7F800000u, 255},  // +inf
      {0x7F800001u, 0x7FFFFFFFu, 0},    // NaN with the sign bit clear
      {0x80000000u, 0x807FFFFFu, 0},    // -0 and the negative subnormals
      {0x80800000u, 0xFF7FFFFFu, 0},    // negative normals
      {0xFF800000u, 0xFF800000u, 0},    // -inf
      {0xFF800001u, 0xFFFFFFFFu, 0},    // NaN with the sign bit set
  };
  for (const Range& range : ranges) {
    INFO("patterns " << range.first << " to " << range.last);
    CHECK(encode_srgb8(std::bit_cast<float>(range.first)) == range.code);
    CHECK(encode_srgb8(std::bit_cast<float>(range.last)) == range.code);
    int wrong = 0;
    for (std::uint64_t bits = range.first; bits <= range.last; bits += 4099)
      wrong += encode_srgb8(std::bit_cast<float>(static_cast<std::uint32_t>(bits))) != range.code;
    CHECK(wrong == 0);
  }
}
