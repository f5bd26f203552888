#pragma once
// CryptoMaterial: the Cryptomatte layer of materials (pace/image/cryptomatte.h), beside the objects'.
// A material's matte is named by world::Material::name — a glTF material's own name, "material
// <index>" for an unnamed one, "default" for glTF's default material (primitives without one) — so
// every surface of a glTF mesh is in one material matte. Meshes without materials (a scene file's
// shapes and OBJ meshes, coloured by their object) are in none; a render none of whose prototypes
// has a material writes no CryptoMaterial layer (docs/images.md).

#include <string>
#include <vector>

#include "pace/world/frame_description.h"

namespace pace::trace {

// Every material of `prototypes` by name, sorted, without repeats: the layer's manifest. Empty: no layer.
[[nodiscard]] std::vector<std::string> material_matte_names(const std::vector<world::Prototype>& prototypes);

// Per prototype, per material (Prototype::materials), its name's Cryptomatte ID.
[[nodiscard]] std::vector<std::vector<float>> material_matte_ids(const std::vector<world::Prototype>& prototypes);

}  // namespace pace::trace
