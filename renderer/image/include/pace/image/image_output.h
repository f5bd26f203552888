#pragma once
// Image files: OpenEXR for renders, PNG for quick looks. EXR written through OpenEXR, PNG's chunks by
// pace (the bytes OpenImageIO's writers gave with the same settings, but for zip and zips EXR chunks
// and PNG's IDAT, which pace deflates with ISA-L's igzip: the same pixels; docs/images.md); read back through
// OpenImageIO by image_input.h (pace_image_input), checked whole on disk by frame_file_check.h.

#include <string>
#include <string_view>
#include <vector>

#include "pace/image/image.h"

namespace pace::image {

enum class ExrCompression { none, zip, zips, piz, rle, pxr24, b44, dwaa };

// Frames per second when nothing says otherwise: a scene without "fps", `pace gif` without --fps.
inline constexpr double default_fps = 24;

struct OutputMetadata {
  double fps = default_fps;  // frames per second of the sequence
  int frame = 0;             // the frame number this image shows
  std::string scene_file;    // the scene it was rendered from
};

// Writes `image` to `path`, the format chosen by the extension (case-insensitive):
//   .exr: RGBA half float, linear, `compression` (chunks compressed on OpenEXR's thread pool); RGB as in memory
//   with A the coverage: associated
//         (premultiplied) alpha, OpenEXR's convention. Attributes "FramesPerSecond" (rational,
//         e.g. 24/1 or 24000/1001), "pace:frame" (int), "pace:scene_file" (string),
//         "pace:background" (colour) and a fixed "DateTime", so identical images give
//         byte-identical files;
//   .png: RGBA 8-bit with straight (unassociated) alpha, as PNG defines it: colour is the
//         foreground where anything covers the pixel, sRGB-encoded (clamped to [0, 1]); alpha is
//         linear; zlib level 3, no row filter (fast to write). Same attributes as text
//         ("FramesPerSecond" "24" or "24000/1001", "pace:background" "r g b").
// See docs/images.md. Missing directories are created. The file is written under a temporary
// name in the target directory and renamed into place, so `path` is either the old file or the
// complete new one. Throws std::invalid_argument for an image whose buffer does not match its
// size or an unsupported extension, std::runtime_error with OpenEXR's message if
// encoding or writing fails.
void write_image(const Image& image, const std::string& path, const OutputMetadata& metadata,
                 ExrCompression compression = ExrCompression::zip);

// True if `path`'s extension is `extension` (".exr", ".png", ...), ignoring case.
bool has_extension(const std::string& path, std::string_view extension);

}  // namespace pace::image
