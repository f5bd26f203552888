#pragma once
// glTF meshes as pace meshes (internal to pace_gltf): every triangle primitive (strips and fans
// turned into triangles; points and lines skipped with a warning) merged into one prototype with
// one material per primitive; POSITION, NORMAL, TEXCOORD_0, COLOR_0, morph targets and every
// JOINTS_n / WEIGHTS_n set.

#include <cstddef>
#include <memory>

#include "accessor_reader.h"
#include "gltf_document.h"
#include "material_table.h"
#include "pace/gltf/gltf_asset.h"

namespace pace::gltf {

// Mesh `index` of the model, or null when it has no triangles to draw. Throws AssetError at the
// primitive or accessor that is wrong: an attribute of the wrong type or count, an index past the
// vertex count, a partial triangle, primitives that disagree on morph targets or skinning.
std::shared_ptr<const Mesh> build_mesh(const Document& document, std::size_t index, const AccessorReader& accessors,
                                       const MaterialTable& materials, const LoadContext& context);

}  // namespace pace::gltf
