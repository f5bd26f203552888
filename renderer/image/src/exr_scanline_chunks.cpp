#include "exr_scanline_chunks.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <exception>
#include <memory>

#include <OpenEXR/IlmThreadPool.h>

#include "exr_zip.h"
#include "half_floats.h"

namespace pace::image {
namespace {

static_assert(std::endian::native == std::endian::little, "EXR is little-endian; pace copies values as they are");

int lines_per_chunk(ExrChunkCoding coding) noexcept { return coding == ExrChunkCoding::zip ? 16 : 1; }

std::size_t bytes_per_pixel(const std::vector<ExrChannelSource>& channels) noexcept {
  std::size_t bytes = 0;
  for (const ExrChannelSource& channel : channels) bytes += channel.half ? sizeof(std::uint16_t) : sizeof(float);
  return bytes;
}

template <typename T>
void append_value(std::vector<unsigned char>& bytes, T value) {
  const std::size_t at = bytes.size();
  bytes.resize(at + sizeof(T));
  std::memcpy(bytes.data() + at, &value, sizeof(T));
}

// A run of consecutive chunks, each as the file holds it: y of its first line, its size, its bytes.
class ChunkRun final : public IlmThread::Task {
 public:
  ChunkRun(IlmThread::TaskGroup* group, const ExrScanlines& scanlines, int first_chunk, int end_chunk,
           std::vector<unsigned char>& bytes, std::exception_ptr& error)
      : IlmThread::Task(group),
        scanlines_(scanlines),
        first_chunk_(first_chunk),
        end_chunk_(end_chunk),
        bytes_(bytes),
        error_(error) {}

  // On a pool thread: an exception is kept for the caller, never let out.
  void execute() override {
    try {
      pack_and_compress();
    } catch (...) {
      error_ = std::current_exception();
    }
  }

 private:
  void pack_and_compress() {
    const int lines = lines_per_chunk(scanlines_.coding);
    // Kept by each pool thread from frame to frame: a compressor's tables and the buffers are large
    // enough that fresh ones a frame cost more in page faults than the packing itself.
    thread_local std::vector<unsigned char> raw;
    thread_local std::vector<unsigned char> compressed;
    thread_local std::unique_ptr<ExrZipCompressor> zip_compressor;
    ExrZipCompressor* zip = nullptr;
    if (scanlines_.coding != ExrChunkCoding::none) {
      if (!zip_compressor) zip_compressor = std::make_unique<ExrZipCompressor>();
      zip = zip_compressor.get();
    }
    // Only what the file keeps goes into bytes_ (a chunk compressed, or raw when that is not
    // smaller): a frame's passes are mostly zeros and constant IDs, which compress 100-fold, so
    // room for the raw chunks there would be memory cleared and faulted in every frame for nothing.
    if (zip == nullptr) {
      bytes_.reserve(static_cast<std::size_t>(end_chunk_ - first_chunk_) *
                     (static_cast<std::size_t>(lines) * static_cast<std::size_t>(scanlines_.width) *
                          bytes_per_pixel(scanlines_.channels) +
                      2 * sizeof(std::int32_t)));
    }
    find_rgba_planes();
    for (int chunk = first_chunk_; chunk < end_chunk_; ++chunk) {
      const int y = chunk * lines;
      const int end = std::min(y + lines, scanlines_.height);
      const unsigned char* data = nullptr;
      std::size_t size = 0;
      if (zip == nullptr) {
        pack_line(y, raw);  // a chunk of one line (none)
        data = raw.data();
        size = raw.size();
      } else {
        size = compress_lines(*zip, y, end, raw, compressed);
        data = compressed.data();
      }
      append_value(bytes_, static_cast<std::int32_t>(y));
      append_value(bytes_, static_cast<std::int32_t>(size));
      bytes_.insert(bytes_.end(), data, data + size);
    }
  }

  // Lines [begin, end) as one zip chunk into `compressed`: packed a line at a time into `line` and
  // predicted at once, while the line is still in the core's cache (a whole Cryptomatte chunk
  // packed first would be read back from memory). Returns the chunk's size in the file: compressed,
  // or raw (rebuilt from the predicted bytes) when deflate cannot make it smaller, as EXR allows.
  std::size_t compress_lines(ExrZipCompressor& zip, int begin, int end, std::vector<unsigned char>& line,
                             std::vector<unsigned char>& compressed) {
    const std::size_t line_bytes = static_cast<std::size_t>(scanlines_.width) * bytes_per_pixel(scanlines_.channels);
    const std::size_t size = static_cast<std::size_t>(end - begin) * line_bytes;
    zip.begin(size);
    for (int y = begin; y < end; ++y) {
      pack_line(y, line);
      zip.add(line.data(), line.size());  // a line's bytes are even in number: halves and floats
    }
    if (compressed.size() < size) compressed.resize(size);
    const std::size_t compressed_size = zip.finish(compressed.data());
    if (compressed_size != 0) return compressed_size;
    zip.restore_raw(compressed.data());
    return size;
  }

  // Whether the half channels are the four of one interleaved RGBA buffer (an image's beauty): then
  // each line of it becomes four planes of halves at once (rgba_to_half_planes), and each channel
  // is copied from its plane. rgba_planes_[c]: the plane of channel c, or -1.
  void find_rgba_planes() {
    rgba_ = nullptr;
    rgba_planes_.assign(scanlines_.channels.size(), -1);
    std::uintptr_t lowest = UINTPTR_MAX;
    int halves = 0;
    for (const ExrChannelSource& channel : scanlines_.channels) {
      if (!channel.half) continue;
      ++halves;
      lowest = std::min(lowest, reinterpret_cast<std::uintptr_t>(channel.first));
    }
    if (halves != 4) return;
    unsigned planes_seen = 0;
    for (std::size_t c = 0; c < scanlines_.channels.size(); ++c) {
      const ExrChannelSource& channel = scanlines_.channels[c];
      if (!channel.half) continue;
      const std::uintptr_t offset = reinterpret_cast<std::uintptr_t>(channel.first) - lowest;
      const auto plane = static_cast<unsigned>(offset / sizeof(float));
      if (channel.stride != 4 || offset % sizeof(float) != 0 || plane >= 4 || (planes_seen & (1u << plane)) != 0) {
        rgba_planes_.assign(scanlines_.channels.size(), -1);
        return;
      }
      planes_seen |= 1u << plane;
      rgba_planes_[c] = static_cast<int>(plane);
      if (plane == 0) rgba_ = channel.first;
    }
  }

  // Line y: its pixels of every channel in turn, in the file's pixel types. `raw` is sized once (its
  // bytes are all overwritten), not grown channel by channel.
  void pack_line(int y, std::vector<unsigned char>& raw) {
    const std::size_t width = static_cast<std::size_t>(scanlines_.width);
    gathered_.resize(width);
    if (rgba_ != nullptr) half_planes_.resize(4 * width);
    std::uint16_t* const planes[4] = {half_planes_.data(), half_planes_.data() + width, half_planes_.data() + 2 * width,
                                      half_planes_.data() + 3 * width};
    const std::size_t line_bytes = width * bytes_per_pixel(scanlines_.channels);
    if (raw.size() != line_bytes) raw.resize(line_bytes);
    unsigned char* out = raw.data();
    const std::size_t row = static_cast<std::size_t>(y) * width;
    if (rgba_ != nullptr) rgba_to_half_planes(rgba_ + row * 4, planes, width);
    for (std::size_t c = 0; c < scanlines_.channels.size(); ++c) {
      const ExrChannelSource& channel = scanlines_.channels[c];
      const float* source = channel.first + row * channel.stride;
      if (rgba_planes_[c] >= 0) {
        std::memcpy(out, planes[rgba_planes_[c]], width * sizeof(std::uint16_t));
        out += width * sizeof(std::uint16_t);
      } else if (channel.half) {
        // Gathered first: the half conversion runs over contiguous floats.
        for (std::size_t x = 0; x < width; ++x) gathered_[x] = source[x * channel.stride];
        floats_to_halves(gathered_.data(), reinterpret_cast<std::uint16_t*>(out), width);
        out += width * sizeof(std::uint16_t);
      } else {
        // A float goes into the chunk as it is: straight from the film.
        for (std::size_t x = 0; x < width; ++x)
          std::memcpy(out + x * sizeof(float), source + x * channel.stride, sizeof(float));
        out += width * sizeof(float);
      }
    }
  }

  const ExrScanlines& scanlines_;
  int first_chunk_;
  int end_chunk_;
  std::vector<unsigned char>& bytes_;
  std::exception_ptr& error_;
  std::vector<float> gathered_;  // one channel of one line, contiguous
  const float* rgba_ = nullptr;  // the interleaved RGBA buffer of the half channels, if they are one
  std::vector<int> rgba_planes_;
  std::vector<std::uint16_t> half_planes_;  // one line of it: R, G, B, A planes of halves
};

}  // namespace

void append_scanline_chunks(const ExrScanlines& scanlines, std::vector<unsigned char>& file) {
  const int lines = lines_per_chunk(scanlines.coding);
  const int chunks = (scanlines.height + lines - 1) / lines;
  // A few runs a worker, so that one slow run does not hold up the rest.
  const int workers = std::max(1, IlmThread::ThreadPool::globalThreadPool().numThreads());
  const int runs = std::min(chunks, 4 * workers);
  std::vector<std::vector<unsigned char>> run_bytes(static_cast<std::size_t>(runs));
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(runs));
  {
    IlmThread::TaskGroup group;  // waits for every run when it goes out of scope
    for (int run = 0; run < runs; ++run) {
      IlmThread::ThreadPool::addGlobalTask(
          new ChunkRun(&group, scanlines, chunks * run / runs, chunks * (run + 1) / runs,
                       run_bytes[static_cast<std::size_t>(run)], errors[static_cast<std::size_t>(run)]));
    }
  }
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
  // The offset table (each chunk's position in the file), then the chunks in order.
  std::size_t total = 0;
  for (const auto& bytes : run_bytes) total += bytes.size();
  const std::size_t table_at = file.size();
  file.reserve(table_at + sizeof(std::uint64_t) * static_cast<std::size_t>(chunks) + total);
  file.resize(table_at + sizeof(std::uint64_t) * static_cast<std::size_t>(chunks));
  std::size_t chunk = 0;
  for (const auto& bytes : run_bytes) {
    for (std::size_t at = 0; at < bytes.size(); ++chunk) {
      const std::uint64_t offset = file.size() + at;
      std::memcpy(file.data() + table_at + chunk * sizeof(offset), &offset, sizeof(offset));
      std::int32_t size = 0;
      std::memcpy(&size, bytes.data() + at + sizeof(std::int32_t), sizeof(size));
      at += 2 * sizeof(std::int32_t) + static_cast<std::size_t>(size);
    }
    file.insert(file.end(), bytes.begin(), bytes.end());
  }
}

}  // namespace pace::image
