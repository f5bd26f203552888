#pragma once
// One Embree BVH (RTCScene) per prototype, built once and instanced by every object using it.

#include <cstddef>

#include "embree_device.h"
#include "material_shading.h"
#include "pace/world/frame_description.h"

namespace pace::trace {

// Throws std::invalid_argument naming prototype `index` and what is wrong: a non-positive or
// non-finite sphere radius; a mesh with no triangles, an index count not a multiple of 3, an index
// past the vertex array, a non-finite position, a normal, texture coordinate or colour count other
// than 0 or the vertex count, a triangle material past the materials, a non-finite material number
// or a texture whose RGBA bytes are not 4 x width x height.
void validate_prototype(const world::Prototype& prototype, std::size_t index);

// The committed BVH of a validated prototype (robust traversal, high build quality since it is
// built once). With `materials` that filter hits, Embree asks them about every hit — camera rays
// (intersection): MASK and single-sided faces; shadow rays (occlusion): MASK — and a hit that is
// not there lets the ray go on; `materials` must outlive the scene. Throws std::runtime_error with Embree's message.
EmbreeScene build_prototype_scene(const EmbreeDevice& device, const world::Prototype& prototype,
                                  const PrototypeMaterials* materials = nullptr);

// The triangles of `mesh` (validated), its vertices placed by `to_world` when given (computed in
// double, rounded once to float), uncommitted and without filters.
EmbreeGeometry mesh_geometry(const EmbreeDevice& device, const world::TriangleMesh& mesh,
                             const glm::dmat4* to_world = nullptr);

// True if shading `prototype` needs its vertex normals interpolated: a deforming mesh with normals,
// or a mesh with normals of which at least one differs (beyond 1e-6, either sign) from its
// triangle's face normal. Flat meshes (planes, boxes) then shade with the geometric normal, which
// is the same.
bool needs_normal_interpolation(const world::Prototype& prototype) noexcept;

}  // namespace pace::trace
