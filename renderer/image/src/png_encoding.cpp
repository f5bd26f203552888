#include "png_encoding.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

#include <fmt/core.h>
#include <png.h>

#include "image_attributes.h"
#include "pace/image/frame_rate.h"
#include "pace/image/srgb.h"

namespace pace::image {
namespace {

// zlib level 3 and no row filter: about 5x faster to encode than libpng's defaults (level 6,
// adaptive filters) on rendered frames, for files about 1.3x larger (bench/README.md).
constexpr int png_compression_level = 3;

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

PngBytes straight_alpha_bytes(const Image& image) {
  PngBytes bytes(image.rgba.size());
  // A pixel with the same four floats as the one before it (the background around an object, a
  // flat colour) has its bytes: copied, not encoded again. Identical by construction.
  std::uint32_t previous[Image::channels] = {};
  for (std::size_t at = 0; at < image.rgba.size(); at += Image::channels) {
    std::uint32_t bits[Image::channels];
    std::memcpy(bits, &image.rgba[at], sizeof(bits));
    if (at > 0 && std::memcmp(bits, previous, sizeof(bits)) == 0) {
      std::memcpy(&bytes[at], &bytes[at - Image::channels], Image::channels);
      continue;
    }
    std::memcpy(previous, bits, sizeof(bits));
    straight_alpha_pixel(&image.rgba[at], image.background, &bytes[at]);
  }
  return bytes;
}

// What libpng's callbacks see: the bytes written so far and the first error.
struct PngSink {
  std::vector<unsigned char>* bytes = nullptr;
  std::string error;
};

void append_png_bytes(png_structp png, png_bytep data, png_size_t length) {
  auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
  bool appended = true;
  try {
    sink->bytes->insert(sink->bytes->end(), data, data + length);
  } catch (const std::bad_alloc&) {
    appended = false;
  }
  if (!appended) png_error(png, "out of memory");  // outside the handler: libpng longjmps
}

void flush_png_bytes(png_structp /*png*/) {}

[[noreturn]] void png_failed(png_structp png, png_const_charp message) {
  auto* sink = static_cast<PngSink*>(png_get_error_ptr(png));
  if (sink->error.empty()) sink->error = message;
  png_longjmp(png, 1);
}

void png_warned(png_structp /*png*/, png_const_charp /*message*/) {}

// The text chunks, in the order pace has always written them. Each string outlives png_write_info.
struct PngText {
  std::string scene_file, fps, frame, colour_space, background;
};

PngText text_chunk_values(const Image& image, const OutputMetadata& metadata) {
  return {metadata.scene_file, format_frame_rate(frame_rate_from_fps(metadata.fps)), fmt::format("{}", metadata.frame),
          "sRGB", fmt::format("{} {} {}", image.background.r, image.background.g, image.background.b)};
}

// Every libpng call, under its setjmp: nothing here owns memory that a longjmp would leak.
bool write_png(png_structp png, png_infop info, const Image& image, PngText& text, const std::vector<png_bytep>& rows) {
  if (setjmp(png_jmpbuf(png))) return false;  // NOLINT(cert-err52-cpp): libpng reports errors so
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_oFFs(png, info, 0, 0, PNG_OFFSET_PIXEL);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_ABSOLUTE);
  png_time time{};  // fixed_date_time: 2000-01-01 00:00:00
  time.year = 2000;
  time.month = 1;
  time.day = 1;
  png_set_tIME(png, info, &time);
  const std::array<std::pair<const char*, std::string*>, 5> entries{{
      {scene_file_attribute, &text.scene_file},
      {frames_per_second_attribute, &text.fps},
      {frame_attribute, &text.frame},
      {colour_space_attribute, &text.colour_space},
      {background_attribute, &text.background},
  }};
  std::array<png_text, entries.size()> chunks{};
  for (std::size_t i = 0; i < entries.size(); ++i) {
    chunks[i].compression = PNG_TEXT_COMPRESSION_NONE;
    chunks[i].key = const_cast<char*>(entries[i].first);
    chunks[i].text = entries[i].second->data();
    chunks[i].text_length = entries[i].second->size();
  }
  png_set_text(png, info, chunks.data(), static_cast<int>(chunks.size()));
  png_set_compression_level(png, png_compression_level);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_write_info(png, info);
  png_write_image(png, const_cast<png_bytepp>(rows.data()));
  png_write_end(png, info);
  return true;
}

}  // namespace

std::vector<unsigned char> encode_png(const Image& image, const OutputMetadata& metadata) {
  PngBytes pixels = straight_alpha_bytes(image);
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  const std::size_t row_bytes = Image::channels * static_cast<std::size_t>(image.width);
  for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = pixels.data() + y * row_bytes;
  PngText text = text_chunk_values(image, metadata);

  std::vector<unsigned char> bytes;
  // Room for the file at its largest (stored blocks: the rows, a filter byte each, zlib's 5 bytes a
  // 16 KiB block, the chunks): it never grows and is never copied; only its written pages are touched.
  const std::size_t raw = pixels.size() + rows.size();
  bytes.reserve(raw + raw / 16384 * 5 + 64 * 1024);
  PngSink sink{&bytes, {}};
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, png_failed, png_warned);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("libpng: out of memory");
  }
  png_set_write_fn(png, &sink, append_png_bytes, flush_png_bytes);
  const bool written = write_png(png, info, image, text, rows);
  png_destroy_write_struct(&png, &info);
  if (!written) throw std::runtime_error(fmt::format("libpng: {}", sink.error));
  return bytes;
}

}  // namespace pace::image
