#pragma once
// The sRGB transfer function (IEC 61966-2-1): the one encoding of linear light for display, used
// by PNG frames, GIFs, contact sheets and plots alike.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

namespace pace::image {

// Linear value to sRGB-encoded, both in [0, 1]; clamped to [0, 1] first, NaN becomes 0.
inline float encode_srgb(float linear) noexcept {
  const float v = std::isnan(linear) ? 0.0f : std::clamp(linear, 0.0f, 1.0f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

inline glm::vec3 encode_srgb(glm::vec3 linear) noexcept {
  return {encode_srgb(linear.r), encode_srgb(linear.g), encode_srgb(linear.b)};
}

// Linear value to an 8-bit sRGB code: the code nearest to 255 * encode(v) with the transfer
// function evaluated exactly (in double), v clamped to [0, 1], NaN as 0. A table lookup and one
// comparison (PNG frames encode a million values a frame): srgb.cpp finds, once, the smallest float
// reaching each code.
std::uint8_t encode_srgb8(float linear) noexcept;

// An sRGB-encoded value in [0, 1] back to linear.
inline float decode_srgb(float encoded) noexcept {
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

}  // namespace pace::image
