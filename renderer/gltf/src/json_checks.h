#pragma once
// The glTF JSON checked before tinygltf reads it (internal to pace_gltf): the JSON syntax with
// line:column, the asset version, required extensions, and everything tinygltf would read bytes
// through — buffers, buffer views, images — against the bytes that exist. tinygltf trusts these
// (it reads an image's buffer view without checking its range), so pace checks them first.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "load_context.h"

namespace pace::gltf {

// An offset, rotation and scale of a textureInfo's texture coordinates (material_table.cpp).
inline constexpr const char* texture_transform_extension = "KHR_texture_transform";

// The extensions pace reads; a file that requires any other is refused, one that only uses another
// is read with a warning naming it.
inline constexpr const char* supported_extensions[] = {
    "KHR_lights_punctual",              // lights
    "KHR_materials_emissive_strength",  // a factor on emissive
    "KHR_mesh_quantization",            // integer attributes: pace reads every component type
    texture_transform_extension,
};

// A JSON value as messages name it: "an object", "the string \"2\"", "an array of 4", "-1".
std::string describe(const nlohmann::json& value);

struct ExternalFile {
  std::filesystem::path path;
  std::uint64_t bytes = 0;  // what to read from its start: a buffer's byteLength; 0 for an image (all of it)
};

// The files beside the asset its buffers and images name, by the name tinygltf asks for them. pace
// resolves URIs itself (RFC 3986 percent-decoding, relative to the asset's directory) and serves
// exactly these; tinygltf decodes a URI its own way ('+' as a space too) and looks under the base
// directory it is given (pace gives it none) and under ".".
using ExternalFiles = std::map<std::string, ExternalFile>;

// Arrays and objects nest at most this deep (an asset needs a handful; extras may need more).
inline constexpr int max_json_depth = 64;

// Parses the JSON text; a syntax error, a number beyond a double or nesting deeper than
// max_json_depth is an AssetError at "line:column".
nlohmann::json parse_json(std::span<const std::uint8_t> text, const LoadContext& context);

// Checks `root` (see above); `bin_bytes` is the size of a GLB's BIN chunk, when there is one.
// Throws AssetError naming the JSON pointer. Returns the external files to serve tinygltf.
ExternalFiles check_document(const nlohmann::json& root, std::optional<std::uint64_t> bin_bytes,
                             const LoadContext& context);

// The name tinygltf looks an external URI up by (its dlib::urldecode).
std::string tinygltf_decoded_uri(const std::string& uri);

}  // namespace pace::gltf
