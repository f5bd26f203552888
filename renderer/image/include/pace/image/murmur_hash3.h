#pragma once
// MurmurHash3's 32-bit x86 variant (Austin Appleby's MurmurHash3_x86_32), the hash Cryptomatte
// names its IDs with.

#include <cstdint>
#include <string_view>

namespace pace::image {

[[nodiscard]] std::uint32_t murmur_hash3_32(std::string_view bytes, std::uint32_t seed = 0) noexcept;

}  // namespace pace::image
