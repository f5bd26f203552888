#pragma once
// Embree's filters for meshes with MASK or single-sided materials: a hit that is not there is
// rejected, and Embree goes on to the next one. One pair of filters (camera rays: intersection;
// shadow rays: occlusion) serves both kinds of mesh that carry materials: a prototype's own mesh,
// whose rays are in its object space, and a still instance's copy baked into world space
// (still_layer.h), whose ray directions go back into the prototype's object space, where
// single-sided faces are judged. Pure functions of the hit, so the image does not depend on the
// order Embree finds hits in.

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "material_shading.h"

namespace pace::trace {

// A baked mesh's filter data: its prototype's materials and the way back to object space.
struct BakedFilter {
  const PrototypeMaterials* materials = nullptr;
  glm::mat3 to_object{1.0f};  // world directions into the prototype's object space
};

// Sets the filters `materials` needs (none when it filters nothing) on a prototype's own mesh,
// traced in object space. `materials` must outlive the geometry.
void set_object_space_filters(RTCGeometry geometry, const PrototypeMaterials& materials) noexcept;

// The same for a mesh baked into world space; `filter` (and its materials) must outlive the geometry.
void set_world_space_filters(RTCGeometry geometry, const BakedFilter& filter) noexcept;

}  // namespace pace::trace
