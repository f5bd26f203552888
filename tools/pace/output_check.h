#pragma once
// Checks of `pace render`'s inputs that are not in the scene file: image size, output
// pattern and location. Each throws std::invalid_argument with a one-line reason, before any
// frame is rendered, so that bad input never leaves partial output behind.

#include <string>
#include <vector>

#include "pace/renderer/image_output.h"
#include "pace/renderer/scene.h"

namespace pace::cli {

// Width and height 1..16384, samples 1..1024, shutter 0..1 frames.
void check_image_settings(int width, int height, int samples, double shutter);

// The pattern must name a writable place (its directory is created if need be) and, when more
// than one frame is rendered, contain a frame placeholder; its extension must be .exr or .png.
void check_output_pattern(const std::string& pattern, const std::vector<int>& frames);

// Every frame of the scene's range, first to last.
std::vector<int> scene_frame_range(const render::Scene& scene);

// Removes temporary frame files (".<name>.pace-tmp-<pid>-…") left in the output directory by a
// render that was killed: those whose process no longer runs. Returns how many it removed.
int remove_stale_temporaries(const std::string& pattern, int frame);

// out/<scene file stem>.####.exr
std::string default_output_pattern(const std::string& scene_file);

// True if `path` is an image that reads back whole (a truncated or corrupt frame is not).
bool is_complete_image(const std::string& path);

// "zip", "piz", … as in OpenEXR; throws std::invalid_argument listing the choices.
render::ExrCompression parse_exr_compression(const std::string& name);

}  // namespace pace::cli
