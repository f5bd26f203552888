#pragma once
// The limits of what pace renders, defined once: the scene loader, the command line, the renderer
// and docs/scene-format.md all use these.

namespace pace::world {

// Image width and height, pixels.
inline constexpr int max_image_side = 16384;
// Samples per pixel: above this a preview is a typo.
inline constexpr int max_samples = 1024;
// Motion-blur shutter interval, frames.
inline constexpr double max_shutter = 1.0;

}  // namespace pace::world
