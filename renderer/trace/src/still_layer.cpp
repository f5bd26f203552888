#include "still_layer.h"

#include <algorithm>

#include "hit_filters.h"
#include "prototype_scene.h"

namespace pace::trace {

namespace {

const glm::dmat4 identity_transform(1.0);

bool untransformed(const world::Instance& instance) noexcept {
  return instance.transform_open == identity_transform && instance.transform_close == identity_transform;
}

// Triangles a baked copy of the mesh `prototype` adds.
std::size_t baked_size(const world::Prototype& prototype) noexcept { return prototype.mesh.indices.size() / 3; }

// The rule select() and update() share, instance by instance in order: an untransformed instance
// shares its prototype's geometry unless the scene holds it already (a geometry is in a scene once).
class GeometrySharing {
 public:
  explicit GeometrySharing(std::size_t prototypes) : shared_(prototypes, false) {}
  bool shares(const world::Instance& instance) {
    if (!untransformed(instance) || shared_[instance.prototype]) return false;
    shared_[instance.prototype] = true;
    return true;
  }

 private:
  std::vector<bool> shared_;
};

}  // namespace

struct StillLayer::Entry {
  std::uint32_t prototype = 0;
  glm::dmat4 transform{1.0};
  bool baked = false;
  world::TriangleMesh shading;          // baked mesh with vertex normals: world normals and the indices
  std::unique_ptr<BakedFilter> filter;  // baked mesh whose materials filter hits; Embree points at it
};

StillLayer::StillLayer(const EmbreeDevice& device) : device_(&device) {}
StillLayer::~StillLayer() = default;
StillLayer::StillLayer(StillLayer&&) noexcept = default;
StillLayer& StillLayer::operator=(StillLayer&&) noexcept = default;

std::vector<std::uint32_t> StillLayer::select(const std::vector<world::Instance>& instances,
                                              const std::vector<world::Prototype>& prototypes, bool motion_blur,
                                              bool bake) {
  std::vector<std::uint32_t> still;
  // The direct case, marked or not: nothing to bake, so nothing to build again if one moves later.
  GeometrySharing direct(prototypes.size());
  const bool all_direct = !motion_blur && std::all_of(instances.begin(), instances.end(), [&](const auto& instance) {
    return !prototypes[instance.prototype].deforming && direct.shares(instance);
  });
  if (all_direct) {
    for (std::uint32_t i = 0; i < instances.size(); ++i) still.push_back(i);
    return still;
  }
  if (!bake) return still;
  GeometrySharing sharing(prototypes.size());
  std::size_t baked = 0;
  for (std::uint32_t i = 0; i < instances.size(); ++i) {
    const world::Instance& instance = instances[i];
    const world::Prototype& prototype = prototypes[instance.prototype];
    if (!instance.still || instance.transform_open != instance.transform_close || prototype.deforming) continue;
    if (!sharing.shares(instance)) {
      if (prototype.kind != world::Prototype::Kind::mesh) continue;
      if (baked + baked_size(prototype) > max_baked_triangles) continue;
      baked += baked_size(prototype);
    }
    still.push_back(i);
  }
  return still;
}

RTCScene StillLayer::update(const std::vector<world::Instance>& instances, const std::vector<std::uint32_t>& still,
                            const std::vector<world::Prototype>& prototypes,
                            const std::vector<EmbreeScene>& prototype_scenes,
                            const std::vector<std::unique_ptr<PrototypeMaterials>>& materials) {
  bool same = returned_ != nullptr && entries_.size() == still.size();
  for (std::size_t g = 0; same && g < still.size(); ++g) {
    const world::Instance& instance = instances[still[g]];
    same = entries_[g].prototype == instance.prototype && entries_[g].transform == instance.transform_open;
  }
  changed_ = !same;
  if (same) return returned_;

  entries_.clear();
  scene_.reset();
  GeometrySharing sharing(prototypes.size());
  for (const std::uint32_t i : still) {
    const world::Instance& instance = instances[i];
    Entry& entry = entries_.emplace_back();
    entry.prototype = instance.prototype;
    entry.transform = instance.transform_open;
    entry.baked = !sharing.shares(instance);
  }
  if (entries_.size() == 1 && !entries_.front().baked) {
    returned_ = prototype_scenes[entries_.front().prototype].get();  // its geometry is ID 0 already
    return returned_;
  }

  // The prototypes' scene settings, so the BVH is built as theirs are.
  scene_ = device_->new_scene();
  rtcSetSceneFlags(scene_.get(), RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_.get(), RTC_BUILD_QUALITY_HIGH);
  for (std::size_t g = 0; g < entries_.size(); ++g) {
    Entry& entry = entries_[g];
    if (!entry.baked) {
      // A geometry may be in several scenes: the prototype's and this one share it.
      rtcAttachGeometryByID(scene_.get(), rtcGetGeometry(prototype_scenes[entry.prototype].get(), 0),
                            static_cast<unsigned>(g));
      continue;
    }
    const world::Prototype& prototype = prototypes[entry.prototype];
    EmbreeGeometry geometry = mesh_geometry(*device_, prototype.mesh, &entry.transform);
    const glm::dmat3 linear(entry.transform);
    if (!prototype.mesh.normals.empty()) {
      const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(linear));
      entry.shading.indices = prototype.mesh.indices;
      entry.shading.normals.reserve(prototype.mesh.normals.size());
      for (const glm::vec3 n : prototype.mesh.normals)
        entry.shading.normals.push_back(glm::vec3(normal_matrix * glm::dvec3(n)));
    }
    const PrototypeMaterials* filtering = materials[entry.prototype].get();
    if (filtering != nullptr && (filtering->filters_camera_rays() || filtering->filters_shadow_rays())) {
      entry.filter = std::make_unique<BakedFilter>(BakedFilter{filtering, glm::mat3(glm::inverse(linear))});
      set_world_space_filters(geometry.get(), *entry.filter);
    }
    rtcSetGeometryBuildQuality(geometry.get(), RTC_BUILD_QUALITY_HIGH);
    rtcCommitGeometry(geometry.get());
    rtcAttachGeometryByID(scene_.get(), geometry.get(), static_cast<unsigned>(g));  // the scene keeps a reference
  }
  rtcCommitScene(scene_.get());
  device_->check("building the scene of still instances");
  returned_ = scene_.get();
  return returned_;
}

const world::TriangleMesh* StillLayer::baked_mesh(std::size_t g) const noexcept {
  const Entry& entry = entries_[g];
  return entry.baked && !entry.shading.normals.empty() ? &entry.shading : nullptr;
}

bool StillLayer::is_baked(std::size_t g) const noexcept { return entries_[g].baked; }

}  // namespace pace::trace
