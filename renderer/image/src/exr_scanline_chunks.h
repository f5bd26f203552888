#pragma once
// The pixels of a scanline EXR file (single part, increasing y, data window from (0, 0)): the
// offset table and the chunks, packed and compressed by pace straight from an image's floats.
// Chunks are compressed side by side on OpenEXR's thread pool and written in order, each one
// alone, so the bytes never depend on the thread count.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pace::image {

// One channel in file order: the float of pixel p (row-major) at first[p * stride], stored as a
// half (rounded to nearest even) or as the float itself.
struct ExrChannelSource {
  const float* first = nullptr;
  std::size_t stride = 1;
  bool half = false;
};

// The compressions pace packs itself: none (one line a chunk), zips (one line, zip), zip (16 lines).
enum class ExrChunkCoding { none, zips, zip };

struct ExrScanlines {
  int width = 0;
  int height = 0;
  std::vector<ExrChannelSource> channels;  // sorted by name, as EXR's channel list is
  ExrChunkCoding coding = ExrChunkCoding::zip;
};

// Appends the offset table and the chunks to `file`, which holds the magic number, version and
// header so far (the table's offsets are positions in `file`).
void append_scanline_chunks(const ExrScanlines& scanlines, std::vector<unsigned char>& file);

}  // namespace pace::image
