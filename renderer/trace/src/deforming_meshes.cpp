#include "deforming_meshes.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <fmt/core.h>

namespace pace::trace {
namespace {

[[noreturn]] void reject(std::size_t entry, const std::string& why) {
  throw std::invalid_argument(fmt::format("deformed mesh {}: {}", entry, why));
}

}  // namespace

void validate_deformed(const std::vector<world::DeformedMesh>& deformed,
                       const std::vector<world::Prototype>& prototypes) {
  std::vector<bool> seen(prototypes.size(), false);
  for (std::size_t i = 0; i < deformed.size(); ++i) {
    const world::DeformedMesh& entry = deformed[i];
    if (entry.prototype >= prototypes.size()) {
      reject(i, fmt::format("prototype {} does not exist (there are {})", entry.prototype, prototypes.size()));
    }
    const world::Prototype& prototype = prototypes[entry.prototype];
    if (!prototype.deforming)
      reject(i, fmt::format("prototype {} (\"{}\") is not deforming", entry.prototype, prototype.name));
    if (seen[entry.prototype]) reject(i, fmt::format("prototype {} is deformed twice", entry.prototype));
    seen[entry.prototype] = true;
    if (entry.positions.size() != prototype.mesh.positions.size()) {
      reject(i, fmt::format("{} positions for the {} vertices of \"{}\"", entry.positions.size(),
                            prototype.mesh.positions.size(), prototype.name));
    }
    if (entry.normals.size() != prototype.mesh.normals.size()) {
      reject(i, fmt::format("{} normals where \"{}\" has {}", entry.normals.size(), prototype.name,
                            prototype.mesh.normals.size()));
    }
    for (std::size_t v = 0; v < entry.positions.size(); ++v) {
      const glm::vec3 p = entry.positions[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        reject(i, fmt::format("vertex {} is not finite", v));
    }
  }
}

std::vector<bool> apply_deformed(const std::vector<world::DeformedMesh>& deformed,
                                 std::vector<world::Prototype>& prototypes,
                                 const std::vector<EmbreeScene>& prototype_scenes, const EmbreeDevice& device) {
  std::vector<bool> changed(prototypes.size(), false);
  for (const world::DeformedMesh& entry : deformed) {
    world::Prototype& prototype = prototypes[entry.prototype];
    RTCScene scene = prototype_scenes[entry.prototype].get();
    RTCGeometry geometry = rtcGetGeometry(scene, 0);
    auto* vertices = static_cast<float*>(rtcGetGeometryBufferData(geometry, RTC_BUFFER_TYPE_VERTEX, 0));
    device.check(fmt::format("reaching the vertices of \"{}\"", prototype.name));
    static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "vertex buffers are packed float3");
    std::memcpy(vertices, entry.positions.data(), entry.positions.size() * sizeof(glm::vec3));
    rtcUpdateGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0);
    rtcCommitGeometry(geometry);
    rtcCommitScene(scene);
    device.check(fmt::format("refitting the BVH of \"{}\"", prototype.name));
    prototype.mesh.positions = entry.positions;
    prototype.mesh.normals = entry.normals;
    changed[entry.prototype] = true;
  }
  return changed;
}

}  // namespace pace::trace
