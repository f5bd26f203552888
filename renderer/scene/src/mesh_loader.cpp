#include "pace/scene/mesh_loader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unordered_map>

#include <fmt/core.h>
#include <tiny_obj_loader.h>

namespace pace::scene {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw std::runtime_error(fmt::format("{}: {}", path, reason));
}

std::string first_line(const std::string& text) {
  const std::size_t end = text.find('\n');
  return text.substr(0, end);
}

}  // namespace

world::Prototype load_obj_mesh(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) fail(path, "no such file");
  if (!std::ifstream(path).good()) fail(path, "cannot be opened for reading");

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config)) {
    const std::string message = first_line(reader.Error());
    fail(path, message.empty() ? "not a readable OBJ file" : message);
  }
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  const std::size_t vertex_count = attrib.vertices.size() / 3;
  const std::size_t normal_count = attrib.normals.size() / 3;
  for (const tinyobj::real_t coordinate : attrib.vertices) {
    if (!std::isfinite(coordinate)) fail(path, "a vertex coordinate is not finite");
  }

  // OBJ indexes positions and normals separately; each distinct (position, normal) pair
  // becomes one mesh vertex.
  world::TriangleMesh mesh;
  bool every_corner_has_normal = true;
  std::vector<glm::vec3> vertex_normals;
  std::unordered_map<std::uint64_t, std::uint32_t> vertex_of_pair;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    std::size_t corner = 0;
    for (std::size_t face = 0; face < shape.mesh.num_face_vertices.size(); ++face) {
      const unsigned corners = shape.mesh.num_face_vertices[face];
      if (corners != 3) {
        fail(path, fmt::format("shape \"{}\" face {} has {} corners after triangulation", shape.name, face, corners));
      }
      for (unsigned k = 0; k < 3; ++k, ++corner) {
        const tinyobj::index_t index = shape.mesh.indices[corner];
        if (index.vertex_index < 0 || static_cast<std::size_t>(index.vertex_index) >= vertex_count) {
          fail(path, fmt::format("shape \"{}\" face {} refers to vertex {} of {}", shape.name, face,
                                 index.vertex_index + 1, vertex_count));
        }
        if (index.normal_index >= 0 && static_cast<std::size_t>(index.normal_index) >= normal_count) {
          fail(path, fmt::format("shape \"{}\" face {} refers to normal {} of {}", shape.name, face,
                                 index.normal_index + 1, normal_count));
        }
        const auto key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(index.vertex_index)) << 32) |
                         static_cast<std::uint32_t>(index.normal_index);
        const auto [slot, is_new] = vertex_of_pair.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
        mesh.indices.push_back(slot->second);
        if (!is_new) continue;
        const auto v = static_cast<std::size_t>(index.vertex_index);
        mesh.positions.emplace_back(attrib.vertices[3 * v], attrib.vertices[3 * v + 1], attrib.vertices[3 * v + 2]);
        glm::vec3 normal(0.0f);
        if (index.normal_index >= 0) {
          const auto n = static_cast<std::size_t>(index.normal_index);
          normal = glm::vec3(attrib.normals[3 * n], attrib.normals[3 * n + 1], attrib.normals[3 * n + 2]);
        }
        const float length = glm::length(normal);
        if (length > 0.0f && std::isfinite(length)) {
          vertex_normals.push_back(normal / length);
        } else {
          every_corner_has_normal = false;
          vertex_normals.emplace_back(0.0f);
        }
      }
    }
  }
  if (mesh.indices.empty()) fail(path, "contains no triangles");
  if (every_corner_has_normal) mesh.normals = std::move(vertex_normals);

  world::Prototype prototype;
  prototype.kind = world::Prototype::Kind::mesh;
  prototype.mesh = std::move(mesh);
  prototype.name = std::filesystem::path(path).filename().string();
  return prototype;
}

}  // namespace pace::scene
