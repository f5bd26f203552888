#pragma once
// Helpers for loops over the lanes of a packet that the compiler turns into SIMD (SSE2, the
// baseline of x86-64): a condition per lane is an int mask, 0 or -1 (all bits set), and a choice
// between two values is made on their bits, never by a branch. GCC if-converts a ternary only
// when both sides are plain values already loaded; selecting by bits always vectorises.

#include <bit>
#include <cstdint>

namespace pace::trace {

using LaneBits = std::int32_t;  // 0 or -1

constexpr LaneBits lane_bits(bool condition) noexcept { return -static_cast<LaneBits>(condition); }

inline float select_lane(LaneBits mask, float if_set, float otherwise) noexcept {
  return std::bit_cast<float>((std::bit_cast<LaneBits>(if_set) & mask) | (std::bit_cast<LaneBits>(otherwise) & ~mask));
}

constexpr LaneBits select_lane(LaneBits mask, LaneBits if_set, LaneBits otherwise) noexcept {
  return (if_set & mask) | (otherwise & ~mask);
}

}  // namespace pace::trace
