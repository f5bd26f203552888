#pragma once
// EXR's ZIP and ZIPS chunk compression, as OpenEXR's Zip compressor defines it (and decodes it):
// the chunk's bytes split into the even ones then the odd ones, each byte replaced by its difference
// to the one before plus 128 (mod 256), then deflated in the zlib format (RFC 1950) by libdeflate.

#include <cstddef>
#include <vector>

struct libdeflate_compressor;

namespace pace::image {

// Deflate's level for EXR zip, libdeflate's 1 (fastest) to 12 (smallest): 4, the level OpenEXR 3.1
// gives zlib by default. Measured (docs/images.md): files within 1.5 % of OpenEXR's, 1.5x (passes)
// to 3x (a mostly-background beauty) less CPU; 2, 3 and 6 cost about the same, 1 more, 9 twice.
inline constexpr int exr_zip_level = 4;

class ExrZipCompressor {
 public:
  explicit ExrZipCompressor(int level = exr_zip_level);
  ~ExrZipCompressor();
  ExrZipCompressor(const ExrZipCompressor&) = delete;
  ExrZipCompressor& operator=(const ExrZipCompressor&) = delete;

  // Compresses `size` raw bytes into `out` (room for `size` bytes); returns the compressed size, or 0
  // when it would not be smaller than `size` (EXR then stores the chunk raw, as OpenEXR does).
  std::size_t compress(const unsigned char* raw, std::size_t size, unsigned char* out);

 private:
  libdeflate_compressor* deflate_;
  std::vector<unsigned char> predicted_;  // the split and predicted bytes, reused chunk to chunk
};

// The byte split and predictor alone (what compress() deflates): `predicted` gets `size` bytes.
void exr_zip_predict(const unsigned char* raw, std::size_t size, unsigned char* predicted) noexcept;

}  // namespace pace::image
