#pragma once
// Floats to the bits of IEEE 754 halves, as EXR stores its HALF channels.

#include <cstddef>
#include <cstdint>

namespace pace::image {

// halves[i] = floats[i] rounded to nearest, ties to even (as Imath and OpenImageIO round): past the
// largest half to infinity, below the smallest subnormal to a signed zero. Eight at a time by the
// F16C instruction where the processor has it.
void floats_to_halves(const float* floats, std::uint16_t* halves, std::size_t count) noexcept;

}  // namespace pace::image
