#include "gltf_buffer.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace pace::exporter {

GltfBuffer::GltfBuffer(tinygltf::Model& model) : model_(model) {
  if (!model_.buffers.empty()) bytes_ = std::move(model_.buffers[0].data);
}

int GltfBuffer::add_view(const void* data, std::size_t bytes, int target, int byte_stride) {
  while (bytes_.size() % 4 != 0) bytes_.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = bytes_.size();
  view.byteLength = bytes;
  view.target = target;
  view.byteStride = static_cast<std::size_t>(byte_stride);
  const auto* first = static_cast<const unsigned char*>(data);
  bytes_.insert(bytes_.end(), first, first + bytes);
  model_.bufferViews.push_back(std::move(view));
  return static_cast<int>(model_.bufferViews.size() - 1);
}

int GltfBuffer::add_accessor(int view, int component_type, int type, std::size_t count, std::vector<double> min,
                             std::vector<double> max) {
  tinygltf::Accessor accessor;
  accessor.bufferView = view;
  accessor.componentType = component_type;
  accessor.type = type;
  accessor.count = count;
  accessor.minValues = std::move(min);
  accessor.maxValues = std::move(max);
  model_.accessors.push_back(std::move(accessor));
  return static_cast<int>(model_.accessors.size() - 1);
}

int GltfBuffer::add_vertices(std::span<const glm::vec3> values, bool with_bounds) {
  const int view = add_view(values.data(), values.size_bytes(), TINYGLTF_TARGET_ARRAY_BUFFER);
  std::vector<double> min, max;
  if (with_bounds && !values.empty()) {
    glm::vec3 low(std::numeric_limits<float>::max()), high(std::numeric_limits<float>::lowest());
    for (const glm::vec3& v : values) {
      low = glm::min(low, v);
      high = glm::max(high, v);
    }
    min = {low.x, low.y, low.z};
    max = {high.x, high.y, high.z};
  }
  return add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, values.size(), std::move(min),
                      std::move(max));
}

int GltfBuffer::add_indices(std::span<const std::uint32_t> indices) {
  const int view = add_view(indices.data(), indices.size_bytes(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  std::vector<double> min, max;
  if (!indices.empty()) {
    const auto [low, high] = std::minmax_element(indices.begin(), indices.end());
    min = {static_cast<double>(*low)};
    max = {static_cast<double>(*high)};
  }
  return add_accessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size(), std::move(min),
                      std::move(max));
}

int GltfBuffer::add_times(std::span<const float> seconds) {
  const int view = add_view(seconds.data(), seconds.size_bytes(), 0);
  return add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, seconds.size(),
                      {static_cast<double>(seconds.front())}, {static_cast<double>(seconds.back())});
}

int GltfBuffer::add_outputs(std::span<const float> values, int width) {
  const int view = add_view(values.data(), values.size_bytes(), 0);
  const int type = width == 4 ? TINYGLTF_TYPE_VEC4 : width == 1 ? TINYGLTF_TYPE_SCALAR : TINYGLTF_TYPE_VEC3;
  return add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, type, values.size() / static_cast<std::size_t>(width), {},
                      {});
}

int GltfBuffer::add_bytes(std::span<const unsigned char> bytes) { return add_view(bytes.data(), bytes.size(), 0); }

int GltfBuffer::add_elements(std::span<const unsigned char> bytes, int byte_stride, int target) {
  return add_view(bytes.data(), bytes.size(), target, byte_stride);
}

void GltfBuffer::finish() {
  while (bytes_.size() % 4 != 0) bytes_.push_back(0);
  if (model_.buffers.empty()) model_.buffers.emplace_back();
  model_.buffers[0].data = std::move(bytes_);
  bytes_.clear();
}

std::vector<unsigned char> serialise_model(tinygltf::Model& model, bool binary) {
  std::ostringstream stream;
  tinygltf::TinyGLTF writer;
  // Images are already in buffer views (or keep their URIs): nothing for tinygltf to encode.
  writer.SetImageWriter(nullptr, nullptr);
  if (!writer.WriteGltfSceneToStream(&model, stream, !binary, binary))
    throw std::runtime_error("tinygltf could not serialise the asset");
  const std::string text = std::move(stream).str();
  return {text.begin(), text.end()};
}

}  // namespace pace::exporter
