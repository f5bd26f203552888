#pragma once
// Texture images (PNG and JPEG, the two glTF allows) decoded to 8-bit RGBA by the stb_image that
// tinygltf is built with. The image's size is read from its header first, so that a hostile file
// cannot make the decoder allocate without bound. Internal to pace_gltf.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "load_context.h"

namespace pace::gltf {

// Larger textures are refused (4 bytes a pixel once decoded).
inline constexpr std::uint64_t max_texture_pixels = std::uint64_t{8192} * 8192;

struct DecodedImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // 4 x width x height, rows from the top
};

// Throws AssetError at `where` when the bytes are not a PNG or JPEG, its header is broken, it is
// larger than max_texture_pixels, or it does not decode.
DecodedImage decode_texture(std::span<const std::uint8_t> bytes, const std::string& where, const LoadContext& context);

}  // namespace pace::gltf
