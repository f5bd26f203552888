#pragma once
// A frame as the bytes of a PNG file, its chunks written by pace (png_chunks.h) and its IDAT
// deflated by the one engine (zlib_stream.h); image_output.h says what the file holds.

#include <vector>

#include "pace/image/image.h"
#include "pace/image/image_output.h"

namespace pace::image {

// The file's bytes. The image is checked by the caller (write_image): rgba matches width x height.
std::vector<unsigned char> encode_png(const Image& image, const OutputMetadata& metadata);

}  // namespace pace::image
