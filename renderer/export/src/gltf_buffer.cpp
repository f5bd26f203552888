#include "gltf_buffer.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <utility>

namespace pace::render {

int GltfBuffer::add_view(const void* data, std::size_t bytes, int target) {
  while (bytes_.size() % 4 != 0) bytes_.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = bytes_.size();
  view.byteLength = bytes;
  view.target = target;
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
  return add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, width == 4 ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3,
                      values.size() / static_cast<std::size_t>(width), {}, {});
}

void GltfBuffer::finish() {
  while (bytes_.size() % 4 != 0) bytes_.push_back(0);
  if (model_.buffers.empty()) model_.buffers.emplace_back();
  model_.buffers[0].data = std::move(bytes_);
  bytes_.clear();
}

}  // namespace pace::render
