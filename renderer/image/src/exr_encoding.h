#pragma once
// A frame as the bytes of an OpenEXR file, written through OpenEXR itself (image_output.h says
// what the file holds). OpenEXR compresses the file's line blocks on its own thread pool.

#include <vector>

#include "pace/image/image.h"
#include "pace/image/image_output.h"

namespace pace::image {

// The file's bytes; throws std::runtime_error with OpenEXR's message if encoding fails. The image
// is checked by the caller (write_image): rgba and the passes match width x height.
std::vector<unsigned char> encode_exr(const Image& image, const OutputMetadata& metadata, ExrCompression compression);

}  // namespace pace::image
