#include "pace/scene/mesh_deformation.h"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace pace::scene {
namespace {

// Vertices are moved in parallel tasks of this many (each vertex on its own: the result does not
// depend on how they are split).
constexpr std::size_t vertices_per_task = 4096;

template <class Body>
void for_each_vertex(std::size_t count, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, vertices_per_task),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t v = range.begin(); v != range.end(); ++v) body(v);
                    });
}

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
  std::vector<std::size_t> active;  // the targets with a weight, in order
  for (std::size_t k = 0; k < mesh.targets.size() && k < weights.size(); ++k) {
    if (weights[k] != 0.0) active.push_back(k);
  }
  if (active.empty()) return vertices;
  const bool moved_normals = !vertices.normals.empty() && std::any_of(active.begin(), active.end(), [&](std::size_t k) {
    return !mesh.targets[k].normals.empty();
  });
  for_each_vertex(vertices.positions.size(), [&](std::size_t v) {
    for (const std::size_t k : active) {
      const auto w = static_cast<float>(weights[k]);
      const gltf::MorphTarget& target = mesh.targets[k];
      vertices.positions[v] += w * target.positions[v];
      if (moved_normals && !target.normals.empty()) vertices.normals[v] += w * target.normals[v];
    }
    if (moved_normals) vertices.normals[v] = unit_or_zero(vertices.normals[v]);
  });
  return vertices;
}

void skin_vertices(const gltf::SkinWeights& skin, std::span<const glm::mat4> joint_matrices, MeshVertices& vertices) {
  const auto influences = static_cast<std::size_t>(skin.influences);
  const bool normals = !vertices.normals.empty();
  for_each_vertex(vertices.positions.size(), [&](std::size_t v) {
    glm::mat4 blend(0.0f);
    float total = 0.0f;
    for (std::size_t i = 0; i < influences; ++i) {
      const float w = skin.weights[v * influences + i];
      if (w == 0.0f) continue;
      blend += w * joint_matrices[skin.joints[v * influences + i]];
      total += w;
    }
    if (total == 0.0f) return;
    vertices.positions[v] = glm::vec3(blend * glm::vec4(vertices.positions[v], 1.0f));
    if (normals) vertices.normals[v] = unit_or_zero(cofactor(glm::mat3(blend)) * vertices.normals[v]);
  });
}

std::vector<glm::mat4> joint_matrices(std::span<const glm::dmat4> joint_world,
                                      std::span<const glm::dmat4> inverse_bind) {
  std::vector<glm::mat4> matrices(joint_world.size());
  for (std::size_t j = 0; j < joint_world.size(); ++j) matrices[j] = glm::mat4(joint_world[j] * inverse_bind[j]);
  return matrices;
}

}  // namespace pace::scene
