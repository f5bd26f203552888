#include "texture_decode.h"

#include <algorithm>
#include <iterator>
#include <optional>

#include <fmt/core.h>
#include <tiny_gltf.h>

#include "pace/gltf/image_format.h"

namespace pace::gltf {

bool is_png(std::span<const std::uint8_t> bytes) noexcept {
  static constexpr std::uint8_t signature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  return bytes.size() >= std::size(signature) && std::equal(std::begin(signature), std::end(signature), bytes.begin());
}

bool is_jpeg(std::span<const std::uint8_t> bytes) noexcept {
  return bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF;
}

namespace {

struct Size {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
};

std::uint32_t big_endian(std::span<const std::uint8_t> bytes, std::size_t at, int count) noexcept {
  std::uint32_t value = 0;
  for (int i = 0; i < count; ++i) value = value << 8 | bytes[at + static_cast<std::size_t>(i)];
  return value;
}

// PNG: the IHDR chunk follows the 8-byte signature (width and height at bytes 16 and 20).
std::optional<Size> png_size(std::span<const std::uint8_t> bytes) noexcept {
  if (bytes.size() < 24 || !is_png(bytes)) return std::nullopt;
  if (bytes[12] != 'I' || bytes[13] != 'H' || bytes[14] != 'D' || bytes[15] != 'R') return Size{};
  return Size{big_endian(bytes, 16, 4), big_endian(bytes, 20, 4)};
}

// JPEG: walk the marker segments to the first start-of-frame (SOF0..SOF15 but DHT, JPG and DAC).
std::optional<Size> jpeg_size(std::span<const std::uint8_t> bytes) noexcept {
  if (!is_jpeg(bytes)) return std::nullopt;
  std::size_t at = 2;
  while (at + 4 <= bytes.size() && bytes[at] == 0xFF) {
    const std::uint8_t marker = bytes[at + 1];
    if (marker == 0xFF) {  // fill byte
      ++at;
      continue;
    }
    const std::uint32_t length = big_endian(bytes, at + 2, 2);
    const bool frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (frame) {
      if (at + 9 > bytes.size()) break;
      return Size{big_endian(bytes, at + 7, 2), big_endian(bytes, at + 5, 2)};
    }
    if (length < 2) break;
    at += 2 + length;
  }
  return Size{};
}

}  // namespace

DecodedImage decode_texture(std::span<const std::uint8_t> bytes, const std::string& where, const LoadContext& context) {
  std::optional<Size> size = png_size(bytes);
  if (!size) size = jpeg_size(bytes);
  if (!size) context.fail(where, "not a PNG or JPEG image (the image formats of glTF 2.0)");
  if (size->width == 0 || size->height == 0) context.fail(where, "the image's header gives no size");
  if (std::uint64_t(size->width) * size->height > max_texture_pixels) {
    context.fail(where, fmt::format("the image is {}x{}, more than the {} pixels a texture may have", size->width,
                                    size->height, max_texture_pixels));
  }
  tinygltf::Image image;
  std::string error, warning;
  // tinygltf's own decoder (stb_image); without options it expands every image to RGBA.
  if (!tinygltf::LoadImageData(&image, 0, &error, &warning, 0, 0, bytes.data(), static_cast<int>(bytes.size()),
                               nullptr) ||
      image.width <= 0 || image.height <= 0 || image.component != 4) {
    context.fail(where, "cannot decode the image (broken or truncated)");
  }
  DecodedImage decoded;
  decoded.width = image.width;
  decoded.height = image.height;
  const std::size_t values = 4 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  decoded.rgba.resize(values);
  if (image.bits == 16 && image.image.size() == 2 * values) {
    // 16-bit PNG: keep the high byte of each little-endian value (stb returns them in host order).
    for (std::size_t i = 0; i < values; ++i) decoded.rgba[i] = image.image[2 * i + 1];
  } else if (image.bits == 8 && image.image.size() == values) {
    std::copy(image.image.begin(), image.image.end(), decoded.rgba.begin());
  } else {
    context.fail(where, "cannot decode the image (unexpected pixel layout)");
  }
  return decoded;
}

}  // namespace pace::gltf
