#include "prototype_scene.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <fmt/core.h>

namespace pace::render {
namespace {

[[noreturn]] void reject(const Prototype& prototype, std::size_t index, const std::string& why) {
  throw std::invalid_argument(fmt::format("prototype {} (\"{}\"): {}", index, prototype.name, why));
}

EmbreeGeometry sphere_geometry(const EmbreeDevice& device, const Prototype& prototype) {
  EmbreeGeometry geometry = device.new_geometry(RTC_GEOMETRY_TYPE_SPHERE_POINT);
  auto* point = static_cast<float*>(
      rtcSetNewGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
  device.check("allocating the sphere point");
  point[0] = point[1] = point[2] = 0.0f;
  point[3] = static_cast<float>(prototype.sphere_radius);
  return geometry;
}

EmbreeGeometry mesh_geometry(const EmbreeDevice& device, const TriangleMesh& mesh) {
  EmbreeGeometry geometry = device.new_geometry(RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* positions = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
  auto* indices = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
      geometry.get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), mesh.indices.size() / 3));
  device.check("allocating mesh buffers");
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    positions[3 * v] = mesh.positions[v].x;
    positions[3 * v + 1] = mesh.positions[v].y;
    positions[3 * v + 2] = mesh.positions[v].z;
  }
  std::memcpy(indices, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t));
  return geometry;
}

}  // namespace

void validate_prototype(const Prototype& prototype, std::size_t index) {
  if (prototype.kind == Prototype::Kind::sphere) {
    if (!(prototype.sphere_radius > 0.0) || !std::isfinite(prototype.sphere_radius)) {
      reject(prototype, index, fmt::format("sphere radius {} must be positive and finite", prototype.sphere_radius));
    }
    return;
  }
  const TriangleMesh& mesh = prototype.mesh;
  if (mesh.indices.empty()) reject(prototype, index, "mesh has no triangles");
  if (mesh.indices.size() % 3 != 0) {
    reject(prototype, index, fmt::format("mesh has {} indices, not a multiple of 3", mesh.indices.size()));
  }
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= mesh.positions.size()) {
      reject(prototype, index,
             fmt::format("index {} is {}, past the {} vertices", i, mesh.indices[i], mesh.positions.size()));
    }
  }
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::vec3 p = mesh.positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      reject(prototype, index, fmt::format("vertex {} is not finite", v));
    }
  }
  if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size()) {
    reject(prototype, index,
           fmt::format("mesh has {} normals for {} vertices (need 0 or one each)", mesh.normals.size(),
                       mesh.positions.size()));
  }
}

bool needs_normal_interpolation(const Prototype& prototype) noexcept {
  const TriangleMesh& mesh = prototype.mesh;
  if (prototype.kind != Prototype::Kind::mesh || mesh.normals.empty()) return false;
  constexpr float tolerance = 1e-6f;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::vec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
                    c = mesh.positions[mesh.indices[t + 2]];
    const glm::vec3 cross = glm::cross(b - a, c - a);
    const float length = glm::length(cross);
    if (!(length > 0.0f)) return true;  // a degenerate triangle: keep its vertex normals
    const glm::vec3 face = cross / length;
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 n = mesh.normals[mesh.indices[t + static_cast<std::size_t>(k)]];
      const float n_length = glm::length(n);
      if (!(n_length > 0.0f)) return true;
      const glm::vec3 unit = n / n_length;
      if (glm::length(unit - face) > tolerance && glm::length(unit + face) > tolerance) return true;
    }
  }
  return false;
}

EmbreeScene build_prototype_scene(const EmbreeDevice& device, const Prototype& prototype) {
  EmbreeScene scene = device.new_scene();
  rtcSetSceneFlags(scene.get(), RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene.get(), RTC_BUILD_QUALITY_HIGH);
  EmbreeGeometry geometry = prototype.kind == Prototype::Kind::sphere ? sphere_geometry(device, prototype)
                                                                      : mesh_geometry(device, prototype.mesh);
  rtcSetGeometryBuildQuality(geometry.get(), RTC_BUILD_QUALITY_HIGH);
  rtcCommitGeometry(geometry.get());
  rtcAttachGeometryByID(scene.get(), geometry.get(), 0);  // the scene keeps its own reference
  rtcCommitScene(scene.get());
  device.check(fmt::format("building the BVH of prototype \"{}\"", prototype.name));
  return scene;
}

}  // namespace pace::render
