#pragma once
// EXR's ZIP and ZIPS chunk compression, as OpenEXR's Zip compressor defines it (and decodes it):
// the chunk's bytes split into the even ones then the odd ones, each byte replaced by its difference
// to the one before plus 128 (mod 256), then deflated in the zlib format (RFC 1950) by pace's one
// deflate engine (zlib_stream.h).

#include <cstddef>
#include <vector>

#include "zlib_stream.h"

namespace pace::image {

class ExrZipCompressor {
 public:
  explicit ExrZipCompressor(int level = deflate_level);  // the engine's one default (zlib_stream.h)

  // Compresses `size` raw bytes into `out` (room for `size` bytes); returns the compressed size, or 0
  // when it would not be smaller than `size` (EXR then stores the chunk raw, as OpenEXR does).
  std::size_t compress(const unsigned char* raw, std::size_t size, unsigned char* out);

 private:
  ZlibStream deflate_;
  std::vector<unsigned char> predicted_;  // the split and predicted bytes, reused chunk to chunk
};

// The byte split and predictor alone (what compress() deflates): `predicted` gets `size` bytes.
void exr_zip_predict(const unsigned char* raw, std::size_t size, unsigned char* predicted) noexcept;

}  // namespace pace::image
