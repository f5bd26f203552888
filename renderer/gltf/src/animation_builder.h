#pragma once
// glTF animations as anim curves (internal to pace_gltf): each channel's sampler read, checked and
// keyed in frames — vectors as anim Curves (STEP: step, LINEAR: linear, CUBICSPLINE: Hermite with
// the file's broken tangents), rotations as anim QuaternionCurves, morph weights as one Curve per
// target.

#include <vector>

#include "accessor_reader.h"
#include "gltf_document.h"
#include "pace/gltf/gltf_asset.h"

namespace pace::gltf {

// Every animation of the model; asset.nodes and asset.meshes must be built (channels are checked
// against their nodes). Throws AssetError at the channel, sampler or accessor that is wrong: an
// unknown interpolation, input times not increasing, an output of the wrong type or count, an
// animated node with a matrix, weights for a mesh without morph targets.
std::vector<Animation> build_animations(const Document& document, const AccessorReader& accessors, const Asset& asset,
                                        const LoadContext& context);

}  // namespace pace::gltf
