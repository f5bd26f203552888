#pragma once
// The node hierarchy of a glTF file and what hangs from it (internal to pace_gltf): nodes with their
// names and transforms, the scene to show, skins, cameras and KHR_lights_punctual lights, every
// reference checked.

#include <vector>

#include "accessor_reader.h"
#include "gltf_document.h"
#include "pace/gltf/gltf_asset.h"

namespace pace::gltf {

// Fills asset.nodes, scene_nodes, skins, cameras and lights from the model; asset.meshes must be
// built already (node weights and skins are checked against their meshes). Throws AssetError at
// the node, scene, skin, camera or light that is wrong: a reference out of range, a node with two
// parents, a cycle, a chain of parents deeper than max_node_depth, a non-finite or degenerate
// transform, a skinned node whose mesh has no joints or names joints its skin lacks.
void build_scene_graph(const Document& document, const AccessorReader& accessors, Asset& asset,
                       const LoadContext& context);

}  // namespace pace::gltf
