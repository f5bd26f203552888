#pragma once
// What an embedded image is, from its first bytes: the one PNG (and JPEG) detector of pace, for the
// loader's texture decoding and for export and retime, which must name an image's MIME type.

#include <cstdint>
#include <span>

namespace pace::gltf {

// True when `bytes` begin with PNG's 8-byte signature.
[[nodiscard]] bool is_png(std::span<const std::uint8_t> bytes) noexcept;

// True when `bytes` begin with JPEG's start-of-image marker (FF D8 FF).
[[nodiscard]] bool is_jpeg(std::span<const std::uint8_t> bytes) noexcept;

}  // namespace pace::gltf
