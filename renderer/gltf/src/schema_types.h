#pragma once
// The JSON types of glTF 2.0's properties (the schema's object, array, string, number, boolean,
// index), checked before tinygltf reads the file (internal to pace_gltf). tinygltf skips a
// property of the wrong type as if it were absent, so without this a `primitives` that is an
// object draws nothing and a texture `index` of -1 draws untextured, in silence. A wrong type in a
// property pace reads is refused; in one it does not read (a normal texture's scale, a scene's
// name) it is one warning naming the JSON pointer, and the file is read without it.

#include <nlohmann/json.hpp>

#include "load_context.h"

namespace pace::gltf {

// Checks `root` (an object) as above, and warns once for each extension in `extensionsUsed` that
// pace does not read (supported_extensions). Throws AssetError at the first refused property.
void check_schema_types(const nlohmann::json& root, const LoadContext& context);

}  // namespace pace::gltf
