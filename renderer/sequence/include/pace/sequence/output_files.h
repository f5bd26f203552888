#pragma once
// Where a sequence's frames go: checks of the output pattern and its directory before anything is
// rendered, the default pattern, which frames are already complete on disk, EXR compression names.
// The checks throw InputError with a one-line reason, so bad input never leaves partial output.

#include <string>
#include <vector>

#include "pace/image/image_output.h"

namespace pace::sequence {

// The pattern must name a writable place (its directory is created if need be) and, when more
// than one frame is rendered, contain a frame placeholder; its extension must be .exr or .png.
void check_output_pattern(const std::string& pattern, const std::vector<int>& frames);

// out/<scene file stem>.####.exr
std::string default_output_pattern(const std::string& scene_file);

// True if `path` is a whole frame file: image::check_frame_file (a truncated or corrupt frame is not).
bool is_complete_image(const std::string& path);

// "zip", "piz", … as in OpenEXR; throws InputError listing the choices.
image::ExrCompression parse_exr_compression(const std::string& name);
// The names parse_exr_compression() takes, as one line: "none, zip, zips, ...".
std::string exr_compression_names();

// The frames of `frames` whose file under `pattern` is not complete on disk, or lacks one of
// `required_channels` (the passes a render asks for), in order.
std::vector<int> frames_missing_on_disk(const std::string& pattern, const std::vector<int>& frames,
                                        const std::vector<std::string>& required_channels = {});

}  // namespace pace::sequence
