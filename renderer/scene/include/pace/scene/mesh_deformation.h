#pragma once
// Morph targets and linear blend skinning (glTF 2.0 spec 3.7.2.2 and 3.8): a mesh's rest vertices
// to the vertices of one frame. Pure functions on vertex arrays.

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "pace/gltf/gltf_asset.h"

namespace pace::scene {

struct MeshVertices {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // empty when the mesh has none
};

// rest + Σ_k weights[k] · target_k, for positions and (when both have them) normals, the normals
// normalised after. `weights` has one entry per target; zero weights cost nothing.
MeshVertices morphed(const gltf::Mesh& mesh, std::span<const double> weights);

// Each vertex moved by the blend Σ_i w_i · joint_matrices[j_i] of its influences; normals by that
// blend's cofactor matrix (its inverse transpose up to a positive factor), normalised. A vertex
// whose weights are all zero stays where it is. Joint indices must be below joint_matrices.size().
void skin_vertices(const gltf::SkinWeights& skin, std::span<const glm::mat4> joint_matrices, MeshVertices& vertices);

// The joint matrices of a skin: world transform of joint i times its inverse bind matrix.
std::vector<glm::mat4> joint_matrices(std::span<const glm::dmat4> joint_world,
                                      std::span<const glm::dmat4> inverse_bind);

}  // namespace pace::scene
