#pragma once
// Deforming prototypes (skins, morph targets): each frame's new vertices written into the
// prototype's Embree vertex buffer and its BVH refitted, while rigid prototypes keep the BVH they
// were built with and move only as instances.

#include <cstddef>
#include <vector>

#include "embree_device.h"
#include "pace/world/frame_description.h"

namespace pace::trace {

// Throws std::invalid_argument naming entry i of `deformed` if its prototype does not exist or is
// not deforming, appears twice, or its vertex or normal count differs from the prototype's, or a
// position is not finite.
void validate_deformed(const std::vector<world::DeformedMesh>& deformed,
                       const std::vector<world::Prototype>& prototypes);

// Writes each (validated) entry's vertices into its prototype — the Embree buffer for tracing, the
// prototype's own mesh for shading normals — and refits that prototype's BVH. Returns, per
// prototype, whether it changed. Throws std::runtime_error with Embree's message.
std::vector<bool> apply_deformed(const std::vector<world::DeformedMesh>& deformed,
                                 std::vector<world::Prototype>& prototypes,
                                 const std::vector<EmbreeScene>& prototype_scenes, const EmbreeDevice& device);

}  // namespace pace::trace
