#include "pace/scene/mesh_deformation.h"

#include <cmath>

namespace pace::render {
namespace {

glm::vec3 unit_or_zero(glm::vec3 v) noexcept {
  const float length = glm::length(v);
  return length > 0.0f && std::isfinite(length) ? v / length : glm::vec3(0.0f);
}

// The cofactor matrix of m: det(m) · inverse(m)ᵀ, without the division (so it exists for singular
// blends too). Its columns are cross products of m's columns.
glm::mat3 cofactor(const glm::mat3& m) noexcept {
  return {glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1])};
}

}  // namespace

MeshVertices morphed(const gltf::Mesh& mesh, std::span<const double> weights) {
  MeshVertices vertices{mesh.rest.mesh.positions, mesh.rest.mesh.normals};
  bool moved_normals = false;
  for (std::size_t k = 0; k < mesh.targets.size() && k < weights.size(); ++k) {
    if (weights[k] == 0.0) continue;
    const auto w = static_cast<float>(weights[k]);
    const gltf::MorphTarget& target = mesh.targets[k];
    for (std::size_t v = 0; v < vertices.positions.size(); ++v) vertices.positions[v] += w * target.positions[v];
    if (!vertices.normals.empty() && !target.normals.empty()) {
      for (std::size_t v = 0; v < vertices.normals.size(); ++v) vertices.normals[v] += w * target.normals[v];
      moved_normals = true;
    }
  }
  if (moved_normals) {
    for (glm::vec3& n : vertices.normals) n = unit_or_zero(n);
  }
  return vertices;
}

void skin_vertices(const gltf::SkinWeights& skin, std::span<const glm::mat4> joint_matrices, MeshVertices& vertices) {
  const auto influences = static_cast<std::size_t>(skin.influences);
  const bool normals = !vertices.normals.empty();
  for (std::size_t v = 0; v < vertices.positions.size(); ++v) {
    glm::mat4 blend(0.0f);
    float total = 0.0f;
    for (std::size_t i = 0; i < influences; ++i) {
      const float w = skin.weights[v * influences + i];
      if (w == 0.0f) continue;
      blend += w * joint_matrices[skin.joints[v * influences + i]];
      total += w;
    }
    if (total == 0.0f) continue;
    vertices.positions[v] = glm::vec3(blend * glm::vec4(vertices.positions[v], 1.0f));
    if (normals) vertices.normals[v] = unit_or_zero(cofactor(glm::mat3(blend)) * vertices.normals[v]);
  }
}

std::vector<glm::mat4> joint_matrices(std::span<const glm::dmat4> joint_world,
                                      std::span<const glm::dmat4> inverse_bind) {
  std::vector<glm::mat4> matrices(joint_world.size());
  for (std::size_t j = 0; j < joint_world.size(); ++j) matrices[j] = glm::mat4(joint_world[j] * inverse_bind[j]);
  return matrices;
}

}  // namespace pace::render
