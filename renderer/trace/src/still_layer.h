#pragma once
// Still instances traced without an instance level (RenderSettings::bake_still). Instances that are
// placed the same at every time (world::Instance::still) and rigid meshes go into one scene of their own, whose
// geometry g is the still instance g: an untransformed one shares its prototype's geometry (an identity transform
// changes no bit of a ray), the others are baked — their vertices (and normals) transformed into
// world space once, and again only when the set of still placements changes. A frame with nothing
// else traces that scene directly; otherwise it is one instance of the top level, beside the
// moving instances (renderer.cpp). Baking changes rounding, not what is seen: hits, shading
// normals, texture coordinates, materials and passes are the instanced path's to within float
// rounding (test_render_still.cpp).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "embree_device.h"
#include "material_shading.h"
#include "pace/world/frame_description.h"

namespace pace::trace {

// The most triangles the baked copies of a frame's still instances may hold (a sphere counts as
// one); instances past it stay instanced. A prototype placed many times is one BVH instanced, but a
// BVH per copy baked: about 1 MB a 10,000 triangles (vertices, normals, indices and Embree's BVH),
// so 2,000,000 triangles bound a still scene to about 200 MB (bench/README.md).
inline constexpr std::size_t max_baked_triangles = 2'000'000;

class StillLayer {
 public:
  explicit StillLayer(const EmbreeDevice& device);
  ~StillLayer();
  StillLayer(StillLayer&&) noexcept;
  StillLayer& operator=(StillLayer&&) noexcept;

  // The indices of `instances` (validated) to trace in the still scene, ascending. Every instance of
  // a frame whose instances all sit untransformed, rigid, one per prototype, without motion blur,
  // marked or not: they need no baking. Otherwise, with `bake`, those marked still, the same at
  // both shutter ends, of a mesh prototype that does not deform, while baked copies stay within
  // max_baked_triangles. Spheres stay instanced: Embree traced a scene mixing sphere points and
  // triangles about 3x slower than the same objects instanced (bench/still_benchmark).
  [[nodiscard]] static std::vector<std::uint32_t> select(const std::vector<world::Instance>& instances,
                                                         const std::vector<world::Prototype>& prototypes,
                                                         bool motion_blur, bool bake);

  // The scene whose geometry g is instances[still[g]] (`still` from select()); `materials` per
  // prototype (null: no filters). Built the first time and again only when the still placements
  // change; a single untransformed instance is its prototype's own scene. Throws std::runtime_error
  // with Embree's message.
  RTCScene update(const std::vector<world::Instance>& instances, const std::vector<std::uint32_t>& still,
                  const std::vector<world::Prototype>& prototypes, const std::vector<EmbreeScene>& prototype_scenes,
                  const std::vector<std::unique_ptr<PrototypeMaterials>>& materials);

  // Whether the last update() returned a scene other than the one before (an instance of it in the
  // top level must be pointed at it again).
  [[nodiscard]] bool changed() const noexcept { return changed_; }

  // Geometry g's world-space shading mesh (normals and indices) when it is baked and its prototype
  // has vertex normals; null when it is shared (its prototype's own mesh, untransformed) or has none.
  [[nodiscard]] const world::TriangleMesh* baked_mesh(std::size_t g) const noexcept;
  [[nodiscard]] bool is_baked(std::size_t g) const noexcept;

 private:
  struct Entry;
  const EmbreeDevice* device_;
  EmbreeScene scene_;
  RTCScene returned_ = nullptr;
  bool changed_ = false;
  std::vector<Entry> entries_;  // per geometry ID of scene_ (or of the shared prototype scene)
};

}  // namespace pace::trace
