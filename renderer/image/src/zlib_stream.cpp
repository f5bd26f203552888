#include "zlib_stream.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <isa-l/igzip_lib.h>

namespace pace::image {
namespace {

// igzip's default level buffer for each level (its own sizes: hash tables plus the token buffer).
constexpr std::array<std::size_t, 4> level_buffer_bytes = {ISAL_DEF_LVL0_DEFAULT, ISAL_DEF_LVL1_DEFAULT,
                                                           ISAL_DEF_LVL2_DEFAULT, ISAL_DEF_LVL3_DEFAULT};

}  // namespace

ZlibStream::ZlibStream(int level) : level_(level), stream_(std::make_unique<isal_zstream>()) {
  if (level < ISAL_DEF_MIN_LEVEL || level > ISAL_DEF_MAX_LEVEL) throw std::invalid_argument("igzip levels are 0 to 3");
  level_buffer_.resize(level_buffer_bytes[static_cast<std::size_t>(level)]);
}

ZlibStream::~ZlibStream() = default;

std::size_t ZlibStream::bound(std::size_t size) noexcept {
  // zlib's 2-byte header and 4-byte Adler-32, a stored block's 5-byte header per 65,535 bytes, and
  // igzip's largest block header as slack.
  return size + (size / 65535 + 1) * 5 + 6 + ISAL_DEF_MAX_HDR_SIZE;
}

std::size_t ZlibStream::compress(const unsigned char* raw, std::size_t size, unsigned char* out, std::size_t room) {
  constexpr std::size_t most = std::numeric_limits<std::uint32_t>::max();  // igzip counts in 32 bits
  if (size > most) throw std::length_error("igzip takes at most 4 GiB a stream");
  isal_zstream& stream = *stream_;
  isal_deflate_stateless_init(&stream);
  stream.level = static_cast<std::uint32_t>(level_);
  stream.level_buf = level_buffer_.empty() ? nullptr : level_buffer_.data();
  stream.level_buf_size = static_cast<std::uint32_t>(level_buffer_.size());
  stream.gzip_flag = IGZIP_ZLIB;
  stream.end_of_stream = 1;
  stream.flush = NO_FLUSH;
  stream.next_in = const_cast<unsigned char*>(raw);  // igzip's API is not const; it only reads
  stream.avail_in = static_cast<std::uint32_t>(size);
  stream.next_out = out;
  stream.avail_out = static_cast<std::uint32_t>(std::min(room, most));
  const int result = isal_deflate_stateless(&stream);
  if (result == STATELESS_OVERFLOW) return 0;
  if (result != COMP_OK) throw std::runtime_error("igzip: deflate failed");
  return stream.total_out;
}

}  // namespace pace::image
