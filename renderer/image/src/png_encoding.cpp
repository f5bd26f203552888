#include "png_encoding.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

#include <fmt/core.h>

#include "image_attributes.h"
#include "pace/image/frame_rate.h"
#include "pace/image/srgb.h"
#include "png_chunks.h"
#include "zlib_stream.h"

namespace pace::image {
namespace {

// Every row unfiltered (filter type 0), its IDAT deflated by the one engine (zlib_stream.h).
// Measured with igzip level 1 (docs/images.md): none gives the smallest files on the mostly
// background sphere (9.1 KB against Up's 23 KB and Sub's 24 KB) and the preview (30.1 KB against
// 31.2), 9 % more on a textured asset (26.1 KB against 23.9), and needs no pass over the rows.
constexpr std::uint8_t png_row_filter = 0;

// PNG bytes: straight (unassociated) alpha, as the PNG specification defines it. A covered part of
// a pixel shows the foreground colour F = (RGB - (1 - A) * background) / A; a pixel nothing covers
// keeps the background colour, which straight alpha ignores. Colour sRGB-encoded, alpha linear.
using PngBytes = std::vector<std::uint8_t, DefaultInitAllocator<std::uint8_t>>;  // every byte written

// One pixel's four bytes.
void straight_alpha_pixel(const float* rgba, glm::vec3 background, std::uint8_t* bytes) noexcept {
  const glm::vec3 seen(rgba[0], rgba[1], rgba[2]);
  const float alpha = std::clamp(rgba[3], 0.0f, 1.0f);
  const glm::vec3 straight = alpha > 0.0f ? (seen - (1.0f - alpha) * background) / alpha : seen;
  for (int c = 0; c < 3; ++c) bytes[c] = encode_srgb8(straight[c]);
  bytes[3] = static_cast<std::uint8_t>(std::lround(alpha * 255.0f));
}

// The IDAT's raw data (PNG 7.2): each row's filter type byte, then its pixels' bytes.
void straight_alpha_rows(const Image& image, PngBytes& raw) {
  const std::size_t width = static_cast<std::size_t>(image.width);
  const std::size_t row_bytes = 1 + Image::channels * width;
  raw.resize(row_bytes * static_cast<std::size_t>(image.height));
  // A pixel with the same four floats as the one before it (the background around an object, a
  // flat colour) has its bytes copied, not encoded again. Identical by construction.
  std::uint32_t previous[Image::channels] = {};
  const std::uint8_t* previous_bytes = nullptr;
  for (std::size_t y = 0; y < static_cast<std::size_t>(image.height); ++y) {
    std::uint8_t* row = raw.data() + y * row_bytes;
    row[0] = png_row_filter;
    for (std::size_t x = 0; x < width; ++x) {
      const float* rgba = &image.rgba[(y * width + x) * Image::channels];
      std::uint8_t* bytes = row + 1 + x * Image::channels;
      std::uint32_t bits[Image::channels];
      std::memcpy(bits, rgba, sizeof(bits));
      if (previous_bytes != nullptr && std::memcmp(bits, previous, sizeof(bits)) == 0) {
        std::memcpy(bytes, previous_bytes, Image::channels);
      } else {
        std::memcpy(previous, bits, sizeof(bits));
        straight_alpha_pixel(rgba, image.background, bytes);
      }
      previous_bytes = bytes;
    }
  }
}

void append_bytes(std::vector<unsigned char>& file, std::initializer_list<unsigned char> bytes) {
  file.insert(file.end(), bytes.begin(), bytes.end());
}

void append_big_endian_16(std::vector<unsigned char>& file, std::uint16_t value) {
  append_bytes(file, {static_cast<unsigned char>(value >> 8), static_cast<unsigned char>(value)});
}

// The chunks before IDAT, in libpng's order and with its values, as pace wrote them through libpng
// before (tests/image/test_image_encoding.cpp compares them with OpenImageIO's libpng file).
void append_header_chunks(std::vector<unsigned char>& file, const Image& image, const OutputMetadata& metadata) {
  std::size_t at = begin_png_chunk(file, "IHDR");
  append_big_endian_32(file, static_cast<std::uint32_t>(image.width));
  append_big_endian_32(file, static_cast<std::uint32_t>(image.height));
  append_bytes(file, {8, 6, 0, 0, 0});  // 8 bits, RGBA; deflate, adaptive filtering's set, no interlace
  end_png_chunk(file, at);
  // sRGB with its gAMA and cHRM fallbacks (PNG 11.3.2.5): gamma 1/2.2 x 100,000, the BT.709
  // white point and primaries x 100,000; rendering intent 3, absolute colorimetric.
  at = begin_png_chunk(file, "gAMA");
  append_big_endian_32(file, 45455);
  end_png_chunk(file, at);
  at = begin_png_chunk(file, "sRGB");
  append_bytes(file, {3});
  end_png_chunk(file, at);
  at = begin_png_chunk(file, "cHRM");
  for (const std::uint32_t value : {31270u, 32900u, 64000u, 33000u, 30000u, 60000u, 15000u, 6000u})
    append_big_endian_32(file, value);
  end_png_chunk(file, at);
  at = begin_png_chunk(file, "oFFs");  // image position 0, 0 in pixels
  append_big_endian_32(file, 0);
  append_big_endian_32(file, 0);
  append_bytes(file, {0});
  end_png_chunk(file, at);
  at = begin_png_chunk(file, "tIME");  // fixed_date_time: 2000-01-01 00:00:00
  append_big_endian_16(file, 2000);
  append_bytes(file, {1, 1, 0, 0, 0});
  end_png_chunk(file, at);
  // The text chunks, in the order pace has always written them. A text ends at its first NUL, as
  // libpng's did (tEXt cannot hold one).
  const std::string fps = format_frame_rate(frame_rate_from_fps(metadata.fps));
  const std::string frame = fmt::format("{}", metadata.frame);
  const std::string background = fmt::format("{} {} {}", image.background.r, image.background.g, image.background.b);
  const std::array<std::pair<std::string_view, std::string_view>, 5> texts{{
      {scene_file_attribute, metadata.scene_file},
      {frames_per_second_attribute, fps},
      {frame_attribute, frame},
      {colour_space_attribute, "sRGB"},
      {background_attribute, background},
  }};
  for (const auto& [key, value] : texts) {
    at = begin_png_chunk(file, "tEXt");
    file.insert(file.end(), key.begin(), key.end());
    file.push_back(0);
    const std::string_view text = value.substr(0, value.find('\0'));
    file.insert(file.end(), text.begin(), text.end());
    end_png_chunk(file, at);
  }
}

}  // namespace

std::vector<unsigned char> encode_png(const Image& image, const OutputMetadata& metadata) {
  // Kept by the encoding thread from frame to frame: fresh megabytes a frame cost page faults.
  thread_local PngBytes raw;
  thread_local PngBytes deflated;
  thread_local ZlibStream stream;
  straight_alpha_rows(image, raw);
  deflated.resize(ZlibStream::bound(raw.size()));
  const std::size_t deflated_size = stream.compress(raw.data(), raw.size(), deflated.data(), deflated.size());
  if (deflated_size == 0) throw std::logic_error("PNG: the IDAT stream did not fit in ZlibStream::bound");

  std::vector<unsigned char> file(png_signature.begin(), png_signature.end());
  file.reserve(1024 + metadata.scene_file.size() + deflated_size);
  append_header_chunks(file, image, metadata);
  append_png_chunk(file, "IDAT", deflated.data(), deflated_size);  // one IDAT: any split decodes alike
  append_png_chunk(file, "IEND", nullptr, 0);
  return file;
}

}  // namespace pace::image
