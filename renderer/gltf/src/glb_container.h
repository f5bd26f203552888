#pragma once
// The binary glTF container (.glb): a 12-byte header, a JSON chunk and an optional BIN chunk
// (glTF 2.0 spec, "Binary glTF Layout"). Internal to pace_gltf.

#include <cstdint>
#include <optional>
#include <span>

#include "load_context.h"

namespace pace::gltf {

struct GlbChunks {
  std::span<const std::uint8_t> json;
  std::optional<std::span<const std::uint8_t>> bin;
};

// Whether the bytes start with the GLB magic "glTF".
bool is_glb(std::span<const std::uint8_t> bytes) noexcept;

// Splits a GLB into its chunks, every length checked against the bytes there are (so tinygltf's
// own reading of the container cannot fail or read past them). Throws AssetError naming the
// header or chunk and the byte offset.
GlbChunks split_glb(std::span<const std::uint8_t> bytes, const LoadContext& context);

}  // namespace pace::gltf
