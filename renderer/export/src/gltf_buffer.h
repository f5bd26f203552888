#pragma once
// The one binary buffer of an exported asset: typed arrays appended 4-byte aligned, each with its
// buffer view and accessor in the model. Float data is written as 32-bit floats (glTF's only
// float type for vertices and animation).

#include <cstdint>
#include <span>
#include <vector>

#include <tiny_gltf.h>
#include <glm/glm.hpp>

namespace pace::render {

class GltfBuffer {
 public:
  explicit GltfBuffer(tinygltf::Model& model) : model_(model) {}

  // VEC3 float vertex attribute (ARRAY_BUFFER); with_bounds adds min/max (POSITION needs them).
  int add_vertices(std::span<const glm::vec3> values, bool with_bounds);
  // SCALAR unsigned int triangle indices (ELEMENT_ARRAY_BUFFER), with min/max.
  int add_indices(std::span<const std::uint32_t> indices);
  // SCALAR float animation input (times in seconds), with min/max as glTF requires.
  int add_times(std::span<const float> seconds);
  // VEC3 or VEC4 float animation output, `width` floats per element, no bounds.
  int add_outputs(std::span<const float> values, int width);

  // Moves the bytes into the model's buffer 0 (padded to a multiple of 4).
  void finish();

 private:
  int add_view(const void* data, std::size_t bytes, int target);
  int add_accessor(int view, int component_type, int type, std::size_t count, std::vector<double> min,
                   std::vector<double> max);

  tinygltf::Model& model_;
  std::vector<unsigned char> bytes_;
};

}  // namespace pace::render
