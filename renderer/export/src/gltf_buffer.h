#pragma once
// The one binary buffer of an exported (or retimed) asset: typed arrays appended 4-byte aligned after
// what buffer 0 already holds, each with its buffer view and accessor in the model. Float data is written as 32-bit
// floats (glTF's only float type for vertices and animation).

#include <cstdint>
#include <span>
#include <vector>

#include <tiny_gltf.h>
#include <glm/glm.hpp>

namespace pace::exporter {

class GltfBuffer {
 public:
  // Takes over buffer 0's bytes (if any) until finish().
  explicit GltfBuffer(tinygltf::Model& model);

  // VEC3 float vertex attribute (ARRAY_BUFFER); with_bounds adds min/max (POSITION needs them).
  int add_vertices(std::span<const glm::vec3> values, bool with_bounds);
  // SCALAR unsigned int triangle indices (ELEMENT_ARRAY_BUFFER), with min/max.
  int add_indices(std::span<const std::uint32_t> indices);
  // SCALAR float animation input (times in seconds), with min/max as glTF requires.
  int add_times(std::span<const float> seconds);
  // SCALAR, VEC3 or VEC4 float animation output, `width` (1, 3 or 4) floats per element, no bounds.
  int add_outputs(std::span<const float> values, int width);
  // Bytes of their own buffer view (an image's), no target; returns the view's index.
  int add_bytes(std::span<const unsigned char> bytes);
  // Bytes of an accessor copied from another file, elements `byte_stride` apart (0: packed), for
  // `target` (0, ARRAY_BUFFER or ELEMENT_ARRAY_BUFFER); returns the view's index.
  int add_elements(std::span<const unsigned char> bytes, int byte_stride, int target);

  // Moves the bytes into the model's buffer 0 (padded to a multiple of 4).
  void finish();

 private:
  int add_view(const void* data, std::size_t bytes, int target, int byte_stride = 0);
  int add_accessor(int view, int component_type, int type, std::size_t count, std::vector<double> min,
                   std::vector<double> max);

  tinygltf::Model& model_;
  std::vector<unsigned char> bytes_;
};

// The model as a file: .glb (buffer 0 as its binary chunk) when `binary`, else .gltf JSON with every
// buffer inside as a data: URI. Throws std::runtime_error if tinygltf cannot serialise it.
std::vector<unsigned char> serialise_model(tinygltf::Model& model, bool binary);

}  // namespace pace::exporter
