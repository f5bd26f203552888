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

  // A chunk of `size` raw bytes, streamed a segment at a time so that its raw bytes need never all
  // be in memory at once (a Cryptomatte chunk's 573 KB would not fit the core's cache): begin(size),
  // add() each segment in order (every one of even length but the last), then finish(out) writes
  // the compressed chunk to `out` (room for `size` bytes) and returns its size, or 0 when it would
  // not be smaller than `size`. Then restore_raw(out) writes the chunk's raw bytes to `out` (room
  // for `size`), stored as they are, as OpenEXR does.
  void begin(std::size_t size);
  void add(const unsigned char* segment, std::size_t bytes) noexcept;
  std::size_t finish(unsigned char* out);
  void restore_raw(unsigned char* out) const noexcept;

 private:
  ZlibStream deflate_;
  std::vector<unsigned char> predicted_;  // the split and predicted bytes, reused chunk to chunk
  std::size_t size_ = 0;                  // the chunk's raw bytes
  std::size_t added_ = 0;                 // of which add() has predicted so far
  unsigned char last_pair_[2] = {0, 0};   // raw's last even and odd byte so far
};

}  // namespace pace::image
