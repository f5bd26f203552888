#pragma once
// Image files read back through OpenImageIO: a frame's pixels and the rate it records. A library
// of its own (pace_image_input), so that what only writes frames — `pace render` — never loads
// OpenImageIO and the 260 shared libraries Debian's build of it pulls in.

#include <optional>
#include <string>

#include "pace/image/frame_rate.h"
#include "pace/image/image.h"

namespace pace::image {

// Reads any image OpenImageIO can read back to what write_image was given: 8/16-bit integer files
// are taken to be sRGB-encoded and decoded, float files are used as they are; grey is replicated,
// channels past RGB and alpha are dropped, a file without alpha is opaque (A = 1). Straight alpha
// (PNG) is put back over "pace:background" (black when absent), so RGB is always the frame as
// seen. Throws std::runtime_error "<path>: <OpenImageIO's message>".
Image read_image(const std::string& path);

// The FramesPerSecond an image file records (an EXR rational or a PNG text chunk), if it has a
// valid one. Throws std::runtime_error "<path>: <OpenImageIO's message>" when the file cannot be read.
std::optional<FrameRate> read_frame_rate(const std::string& path);

}  // namespace pace::image
