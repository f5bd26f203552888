#pragma once
// The limits and defaults of what pace renders, defined once: the scene loader, the command line,
// the renderer and docs/scene-format.md all use these.

namespace pace::world {

// Image width and height, pixels.
inline constexpr int max_image_side = 16384;
// Samples per pixel: above this a preview is a typo.
inline constexpr int max_samples = 1024;
// Motion-blur shutter interval, frames.
inline constexpr double max_shutter = 1.0;
// Render threads a request may ask for (0: all cores): more than any machine pace runs on; TBB
// crashed pace with 100000.
inline constexpr int max_threads = 1024;

// What a render gets when nothing says otherwise (trace::RenderSettings, a scene file's "image").
inline constexpr int default_image_width = 640;   // pixels
inline constexpr int default_image_height = 360;  // pixels
inline constexpr int default_samples = 1;         // per pixel: the pixel centre

}  // namespace pace::world
