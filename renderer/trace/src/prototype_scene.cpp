#include "prototype_scene.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <fmt/core.h>

#include "hit_filters.h"
#include "pace/world/finite.h"

namespace pace::trace {
namespace {

[[noreturn]] void reject(const world::Prototype& prototype, std::size_t index, const std::string& why) {
  throw std::invalid_argument(fmt::format("prototype {} (\"{}\"): {}", index, prototype.name, why));
}

EmbreeGeometry sphere_geometry(const EmbreeDevice& device, const world::Prototype& prototype) {
  EmbreeGeometry geometry = device.new_geometry(RTC_GEOMETRY_TYPE_SPHERE_POINT);
  auto* point = static_cast<float*>(
      rtcSetNewGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
  device.check("allocating the sphere point");
  point[0] = point[1] = point[2] = 0.0f;
  point[3] = static_cast<float>(prototype.sphere_radius);
  return geometry;
}

}  // namespace

EmbreeGeometry mesh_geometry(const EmbreeDevice& device, const world::TriangleMesh& mesh, const glm::dmat4* to_world) {
  EmbreeGeometry geometry = device.new_geometry(RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* positions = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
  auto* indices = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
      geometry.get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), mesh.indices.size() / 3));
  device.check("allocating mesh buffers");
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    // Placed in double and rounded once, so a baked vertex is as near its exact place as a float gets.
    const glm::vec3 p =
        to_world == nullptr ? mesh.positions[v] : glm::vec3(*to_world * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0));
    positions[3 * v] = p.x;
    positions[3 * v + 1] = p.y;
    positions[3 * v + 2] = p.z;
  }
  std::memcpy(indices, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t));
  return geometry;
}

namespace {

void validate_texture(const world::Prototype& prototype, std::size_t index, const world::Texture* texture,
                      const world::Material& material) {
  if (texture == nullptr) return;
  if (texture->width <= 0 || texture->height <= 0 ||
      texture->rgba.size() !=
          4 * static_cast<std::size_t>(texture->width) * static_cast<std::size_t>(texture->height)) {
    reject(prototype, index,
           fmt::format("material \"{}\": texture \"{}\" is {}x{} with {} bytes of RGBA", material.name, texture->name,
                       texture->width, texture->height, texture->rgba.size()));
  }
}

void validate_materials(const world::Prototype& prototype, std::size_t index) {
  const world::TriangleMesh& mesh = prototype.mesh;
  if (!mesh.triangle_materials.empty()) {
    if (mesh.triangle_materials.size() != mesh.indices.size() / 3) {
      reject(prototype, index,
             fmt::format("mesh has {} triangle materials for {} triangles", mesh.triangle_materials.size(),
                         mesh.indices.size() / 3));
    }
    for (std::size_t t = 0; t < mesh.triangle_materials.size(); ++t) {
      if (mesh.triangle_materials[t] >= prototype.materials.size()) {
        reject(prototype, index,
               fmt::format("triangle {} has material {}, past the {} materials", t, mesh.triangle_materials[t],
                           prototype.materials.size()));
      }
    }
  }
  for (const world::Material& material : prototype.materials) {
    if (!world::is_finite(material.base_color) ||
        !world::is_finite(glm::vec4(material.emissive, material.alpha_cutoff))) {
      reject(prototype, index, fmt::format("material \"{}\" has a number that is not finite", material.name));
    }
    validate_texture(prototype, index, material.base_color_texture.get(), material);
    validate_texture(prototype, index, material.emissive_texture.get(), material);
  }
}

}  // namespace

void validate_prototype(const world::Prototype& prototype, std::size_t index) {
  if (prototype.kind == world::Prototype::Kind::sphere) {
    if (!(prototype.sphere_radius > 0.0) || !std::isfinite(prototype.sphere_radius)) {
      reject(prototype, index, fmt::format("sphere radius {} must be positive and finite", prototype.sphere_radius));
    }
    return;
  }
  const world::TriangleMesh& mesh = prototype.mesh;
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
  const auto check_per_vertex = [&](std::size_t count, const char* what) {
    if (count != 0 && count != mesh.positions.size()) {
      reject(prototype, index,
             fmt::format("mesh has {} {} for {} vertices (need 0 or one each)", count, what, mesh.positions.size()));
    }
  };
  check_per_vertex(mesh.normals.size(), "normals");
  check_per_vertex(mesh.texcoords.size(), "texture coordinates");
  check_per_vertex(mesh.colors.size(), "colours");
  validate_materials(prototype, index);
}

bool needs_normal_interpolation(const world::Prototype& prototype) noexcept {
  const world::TriangleMesh& mesh = prototype.mesh;
  if (prototype.kind != world::Prototype::Kind::mesh || mesh.normals.empty()) return false;
  if (prototype.deforming) return true;  // its normals change every frame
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

EmbreeScene build_prototype_scene(const EmbreeDevice& device, const world::Prototype& prototype,
                                  const PrototypeMaterials* materials) {
  EmbreeScene scene = device.new_scene();
  const bool deforming = prototype.deforming && prototype.kind == world::Prototype::Kind::mesh;
  // A deforming mesh keeps its topology and gets new vertices every frame: Embree refits its BVH
  // (a per-geometry quality, which Embree honours under a low-quality scene) instead of building
  // it again.
  rtcSetSceneFlags(scene.get(), deforming ? RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_DYNAMIC : RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene.get(), deforming ? RTC_BUILD_QUALITY_LOW : RTC_BUILD_QUALITY_HIGH);
  EmbreeGeometry geometry = prototype.kind == world::Prototype::Kind::sphere ? sphere_geometry(device, prototype)
                                                                             : mesh_geometry(device, prototype.mesh);
  rtcSetGeometryBuildQuality(geometry.get(), deforming ? RTC_BUILD_QUALITY_REFIT : RTC_BUILD_QUALITY_HIGH);
  if (materials != nullptr) set_object_space_filters(geometry.get(), *materials);
  rtcCommitGeometry(geometry.get());
  rtcAttachGeometryByID(scene.get(), geometry.get(), 0);  // the scene keeps its own reference
  rtcCommitScene(scene.get());
  device.check(fmt::format("building the BVH of prototype \"{}\"", prototype.name));
  return scene;
}

}  // namespace pace::trace
