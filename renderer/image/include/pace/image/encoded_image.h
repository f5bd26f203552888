#pragma once
// Compressed images in memory (PNG, JPEG: textures inside glTF files) decoded by OpenImageIO to
// 8-bit RGBA, the values as stored (no colour conversion).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace pace::render {

// Textures larger than this many pixels are refused rather than decoded (4 bytes each).
inline constexpr std::uint64_t max_decoded_image_pixels = std::uint64_t{8192} * 8192;

struct Rgba8Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // 4 x width x height, rows from the top
};

// Decodes `bytes`. The format comes from the bytes' signature (PNG, JPEG), else from `format_hint`
// (a MIME type such as "image/png" or a file name). Grey images become RGB, missing alpha is 255.
// Throws std::runtime_error with OpenImageIO's message when the bytes do not decode, or when the
// image is empty or larger than max_decoded_image_pixels.
Rgba8Image decode_rgba8(std::span<const std::uint8_t> bytes, const std::string& format_hint);

}  // namespace pace::render
