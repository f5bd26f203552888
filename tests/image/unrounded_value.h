#pragma once
// Floats half cannot hold, for the writers' rounding: ties (1 + 2^-11 rounds down to even, 1 + 3 x
// 2^-11 up), values between halves, half's subnormals and below them, beyond its largest finite
// value (to infinity), negatives and zeros of both signs; spread so that neighbours rarely repeat.

#include <array>
#include <cstddef>

namespace pace::test {

inline float unrounded_value(std::size_t i) noexcept {
  constexpr std::array<float, 12> values = {1.0f + 0x1p-11f,
                                            1.0f + 3 * 0x1p-11f,
                                            0.1f,
                                            1.0f / 3.0f,
                                            3e-6f,
                                            4e-8f,
                                            1e-9f,
                                            65519.0f,
                                            65520.0f,
                                            1e6f,
                                            -0.7071f,
                                            -0.0f};
  return values[(i * 7 + i / 5) % values.size()] * (1.0f + static_cast<float>(i % 3) * 0x1p-12f);
}

}  // namespace pace::test
