#pragma once
// Traces and shades one image tile: 4x4-pixel ray packets, Lambert shading, shadow packets.

#include <cstdint>

#include "frame_context.h"
#include "pace/image/image.h"

namespace pace::trace {

struct TileRect {
  int x0, y0, x1, y1;  // pixels [x0, x1) x [y0, y1)
};

struct RayCounts {
  std::uint64_t primary = 0;
  std::uint64_t shadow = 0;
};

// Writes the tile's pixels of `image` (and nothing else, so tiles may run concurrently).
// Each pixel's value depends only on the frame and its coordinates.
RayCounts trace_tile(const FrameContext& frame, TileRect tile, image::Image& image) noexcept;

}  // namespace pace::trace
