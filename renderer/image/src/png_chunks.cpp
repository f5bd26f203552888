#include "png_chunks.h"

#include <stdexcept>

#include <zlib.h>

namespace pace::image {

void append_big_endian_32(std::vector<unsigned char>& bytes, std::uint32_t value) {
  for (const int shift : {24, 16, 8, 0}) bytes.push_back(static_cast<unsigned char>(value >> shift));
}

std::size_t begin_png_chunk(std::vector<unsigned char>& file, std::string_view type) {
  append_big_endian_32(file, 0);
  file.insert(file.end(), type.begin(), type.end());
  return file.size();
}

void end_png_chunk(std::vector<unsigned char>& file, std::size_t data_at) {
  const std::size_t length = file.size() - data_at;
  if (length > 0x7fffffffu) throw std::length_error("a PNG chunk holds at most 2^31 - 1 bytes");
  for (std::size_t i = 0; i < 4; ++i) file[data_at - 8 + i] = static_cast<unsigned char>(length >> (24 - 8 * i));
  const unsigned char* typed = file.data() + data_at - 4;  // the CRC covers the type and the data
  const auto crc = crc32(crc32(0, nullptr, 0), typed, static_cast<uInt>(length + 4));
  append_big_endian_32(file, static_cast<std::uint32_t>(crc));
}

void append_png_chunk(std::vector<unsigned char>& file, std::string_view type, const unsigned char* data,
                      std::size_t size) {
  const std::size_t data_at = begin_png_chunk(file, type);
  file.insert(file.end(), data, data + size);
  end_png_chunk(file, data_at);
}

}  // namespace pace::image
