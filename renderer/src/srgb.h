#pragma once
// The sRGB transfer function (IEC 61966-2-1), for 8-bit files.

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pace::render {

// Linear value to an 8-bit sRGB code, clamped to [0, 1] first; NaN becomes 0.
inline std::uint8_t encode_srgb8(float linear) noexcept {
  const float v = std::isnan(linear) ? 0.0f : std::clamp(linear, 0.0f, 1.0f);
  const float encoded = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
  return static_cast<std::uint8_t>(std::lround(encoded * 255.0f));
}

// An sRGB-encoded value in [0, 1] back to linear.
inline float decode_srgb(float encoded) noexcept {
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

}  // namespace pace::render
