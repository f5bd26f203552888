#pragma once
// Floats to the bits of IEEE 754 halves, as EXR stores its HALF channels.

#include <cstddef>
#include <cstdint>

namespace pace::image {

// halves[i] = floats[i] rounded to nearest, ties to even (as Imath and OpenImageIO round): past the
// largest half to infinity, below the smallest subnormal to a signed zero. Eight at a time by the
// F16C instruction where the processor has it.
void floats_to_halves(const float* floats, std::uint16_t* halves, std::size_t count) noexcept;

// The same rounding, from `count` pixels of four interleaved floats (RGBA) to four planes:
// planes[c][i] = the half of floats[4 * i + c]. Four pixels at a time by F16C (a 4x4 transpose
// in registers), so an image's RGBA rows need no gathering into one contiguous channel first.
void rgba_to_half_planes(const float* floats, std::uint16_t* const planes[4], std::size_t count) noexcept;

}  // namespace pace::image
