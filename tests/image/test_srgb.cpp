// 8-bit sRGB codes against the IEC 61966-2-1 formula evaluated here in double: the code nearest to
// 255 * encode(v), everywhere in [0, 1] and on both sides of every boundary between codes.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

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
