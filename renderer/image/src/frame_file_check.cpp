#include "pace/image/frame_file_check.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <OpenEXR/openexr.h>
#include <zlib.h>

#include "png_chunks.h"

namespace pace::image {
namespace {

namespace fs = std::filesystem;

constexpr std::array<unsigned char, 4> exr_magic{0x76, 0x2f, 0x31, 0x01};

// OpenEXR's core library prints its errors on stderr unless told otherwise: a truncated frame is
// an answer here, not a message.
void ignore_exr_error(exr_const_context_t, exr_result_t, const char*) {}

// Closes what exr_start_read opened, on every way out.
struct ExrReadContext {
  exr_context_t context = nullptr;
  ExrReadContext() = default;
  ExrReadContext(const ExrReadContext&) = delete;
  ExrReadContext& operator=(const ExrReadContext&) = delete;
  ~ExrReadContext() {
    if (context != nullptr) exr_finish(&context);
  }
};

bool exr_part_complete(exr_const_context_t context, int part, std::uintmax_t file_size) {
  exr_storage_t storage{};
  if (exr_get_storage(context, part, &storage) != EXR_ERR_SUCCESS || storage != EXR_STORAGE_SCANLINE) return false;
  exr_attr_box2i_t window{};
  int32_t lines_per_block = 0;
  if (exr_get_data_window(context, part, &window) != EXR_ERR_SUCCESS ||
      exr_get_scanlines_per_chunk(context, part, &lines_per_block) != EXR_ERR_SUCCESS || lines_per_block < 1) {
    return false;
  }
  for (int64_t y = window.min.y; y <= window.max.y; y += lines_per_block) {
    exr_chunk_info_t block{};
    if (exr_read_scanline_chunk_info(context, part, static_cast<int>(y), &block) != EXR_ERR_SUCCESS) return false;
    if (block.data_offset > file_size || block.packed_size > file_size - block.data_offset) return false;
  }
  return true;
}

FrameFileCheck check_exr(const std::string& path, std::uintmax_t file_size) {
  exr_context_initializer_t initializer = EXR_DEFAULT_CONTEXT_INITIALIZER;
  initializer.error_handler_fn = ignore_exr_error;
  ExrReadContext read;
  if (exr_start_read(&read.context, path.c_str(), &initializer) != EXR_ERR_SUCCESS) return {};
  int parts = 0;
  if (exr_get_count(read.context, &parts) != EXR_ERR_SUCCESS || parts < 1) return {};
  for (int part = 0; part < parts; ++part)
    if (!exr_part_complete(read.context, part, file_size)) return {};
  const exr_attr_chlist_t* channels = nullptr;
  if (exr_get_channels(read.context, 0, &channels) != EXR_ERR_SUCCESS || channels == nullptr) return {};
  FrameFileCheck check{true, {}};
  for (int c = 0; c < channels->num_channels; ++c)
    check.channels.emplace_back(channels->entries[c].name.str,
                                static_cast<std::size_t>(channels->entries[c].name.length));
  return check;
}

std::uint32_t big_endian_32(const unsigned char* bytes) noexcept {
  return (std::uint32_t{bytes[0]} << 24) | (std::uint32_t{bytes[1]} << 16) | (std::uint32_t{bytes[2]} << 8) |
         std::uint32_t{bytes[3]};
}

// OpenImageIO's names for a PNG's channels, from IHDR's colour type (a palette reads as RGB, or
// RGBA with a tRNS chunk).
std::vector<std::string> png_channels(unsigned colour_type, bool transparency) {
  switch (colour_type) {
    case 0: return transparency ? std::vector<std::string>{"Y", "A"} : std::vector<std::string>{"Y"};
    case 4: return {"Y", "A"};
    case 2:
    case 3:
      return transparency ? std::vector<std::string>{"R", "G", "B", "A"} : std::vector<std::string>{"R", "G", "B"};
    case 6: return {"R", "G", "B", "A"};
    default: return {};
  }
}

FrameFileCheck check_png(std::ifstream& in, std::uintmax_t file_size) {
  std::uintmax_t position = png_signature.size();
  unsigned colour_type = 0;
  bool transparency = false;
  bool first = true;
  std::vector<unsigned char> chunk;
  while (position + 12 <= file_size) {
    std::array<unsigned char, 8> leader{};  // length, type
    in.seekg(static_cast<std::streamoff>(position));
    if (!in.read(reinterpret_cast<char*>(leader.data()), leader.size())) return {};
    const std::uint32_t length = big_endian_32(leader.data());
    if (length > 0x7fffffffu || length + std::uintmax_t{12} > file_size - position) return {};
    // The CRC covers the type and the data.
    chunk.resize(4 + std::size_t{length} + 4);
    std::memcpy(chunk.data(), leader.data() + 4, 4);
    if (!in.read(reinterpret_cast<char*>(chunk.data() + 4), static_cast<std::streamsize>(length + 4))) return {};
    const std::uint32_t stored_crc = big_endian_32(chunk.data() + 4 + length);
    if (crc32(crc32(0, nullptr, 0), chunk.data(), static_cast<uInt>(4 + length)) != stored_crc) return {};
    const std::string type(reinterpret_cast<const char*>(chunk.data()), 4);
    if (first != (type == "IHDR")) return {};
    if (first) {
      if (length != 13) return {};
      colour_type = chunk[4 + 9];
    }
    first = false;
    if (type == "tRNS") transparency = true;
    position += 12 + std::uintmax_t{length};
    if (type == "IEND") {
      if (position != file_size) return {};
      std::vector<std::string> channels = png_channels(colour_type, transparency);
      if (channels.empty()) return {};
      return {true, std::move(channels)};
    }
  }
  return {};
}

}  // namespace

FrameFileCheck check_frame_file(const std::string& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) return {};
  const std::uintmax_t file_size = fs::file_size(path, error);
  if (error) return {};
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, png_signature.size()> head{};
  if (!in.read(reinterpret_cast<char*>(head.data()), head.size())) return {};
  if (std::equal(exr_magic.begin(), exr_magic.end(), head.begin())) return check_exr(path, file_size);
  if (head == png_signature) return check_png(in, file_size);
  return {};
}

}  // namespace pace::image
