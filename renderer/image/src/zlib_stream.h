#pragma once
// The one deflate engine of every zlib (RFC 1950) stream pace writes: EXR's zip and zips chunks
// (exr_zip.h) and PNG's IDAT (png_encoding.cpp). It is Intel's ISA-L igzip, called stateless (the
// whole input in one call) with a level buffer that each ZlibStream keeps from call to call.

#include <cstddef>
#include <memory>
#include <vector>

struct isal_zstream;

namespace pace::image {

// igzip's level, 0 (fastest) to 3: 1. Measured on rendered frames (docs/images.md, "Compression"):
// 4-14x less CPU than libdeflate's level 4 (pace's EXR engine before) for EXR chunks 6-60 % larger,
// 20-60x less than zlib's level 3 (PNG's before) for PNGs 55 % smaller to 21 % larger. Level 0
// saves a further 8-45 % of that CPU for files 1.2-2.5x larger; 2 gives 1's bytes in 1's time; 3
// costs about libdeflate's CPU.
inline constexpr int deflate_level = 1;

class ZlibStream {
 public:
  explicit ZlibStream(int level = deflate_level);
  ~ZlibStream();
  ZlibStream(const ZlibStream&) = delete;
  ZlibStream& operator=(const ZlibStream&) = delete;

  // Deflates `size` raw bytes into one zlib stream at `out` (room for `room` bytes); returns its
  // size, or 0 when it does not fit in `room`. The same input gives the same bytes every call.
  std::size_t compress(const unsigned char* raw, std::size_t size, unsigned char* out, std::size_t room);

  // Room in which compress() always fits `size` bytes (at worst stored blocks; 5 bytes each 64 KiB).
  static std::size_t bound(std::size_t size) noexcept;

 private:
  int level_;
  std::unique_ptr<isal_zstream> stream_;     // igzip's state: tens of KiB, kept rather than on the stack
  std::vector<unsigned char> level_buffer_;  // the level's hash tables and tokens, reused call to call
};

}  // namespace pace::image
