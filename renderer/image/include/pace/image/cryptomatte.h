#pragma once
// Cryptomatte (Psyop's specification, 1.2.0): ID mattes as ranked (ID, coverage) pairs per pixel.
// Names hash with MurmurHash3_32 (seed 0); the hash becomes a float ID by `uint32_to_float32` (its
// bits, the exponent clamped to 1..254 so that no ID is a denormal, inf or NaN); the manifest maps
// each name to the 8 hex digits of its ID's bits; a layer's header attributes live under
// "cryptomatte/<key>/", the key the first 7 hex digits of the layer name's hash.

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pace::image {

// The layers pace writes object and material mattes into, and their level: 6 ranks in 3 RGBA
// channel groups.
inline constexpr std::string_view cryptomatte_object_layer = "CryptoObject";
inline constexpr std::string_view cryptomatte_material_layer = "CryptoMaterial";
inline constexpr int cryptomatte_ranks = 6;

// `uint32_to_float32` of the specification.
[[nodiscard]] float cryptomatte_id_from_hash(std::uint32_t hash) noexcept;
// The ID of a name: uint32_to_float32(MurmurHash3_32(name, 0)).
[[nodiscard]] float cryptomatte_id(std::string_view name) noexcept;
// The 8 lower-case hex digits of an ID's bits, as the manifest holds them ("13851a76").
[[nodiscard]] std::string cryptomatte_hex(float id);
// The metadata key of a layer: the first 7 hex digits of MurmurHash3_32(layer name).
[[nodiscard]] std::string cryptomatte_key(std::string_view layer);
// The layer's channel names, rank pairs in order: "<layer>00.R", ".G", ".B", ".A", "<layer>01.R", ...
[[nodiscard]] std::vector<std::string> cryptomatte_channel_names(std::string_view layer);
// The manifest, a JSON object of name: hex, names sorted and without repeats.
[[nodiscard]] std::string cryptomatte_manifest(std::vector<std::string> names);
// The header attributes of a layer (name, hash, conversion, manifest), each "cryptomatte/<key>/...".
[[nodiscard]] std::vector<std::pair<std::string, std::string>> cryptomatte_attributes(
    std::string_view layer, const std::vector<std::string>& names);

}  // namespace pace::image
