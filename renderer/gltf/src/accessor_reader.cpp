#include "accessor_reader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <fmt/format.h>

namespace pace::gltf {
namespace {

// Larger than any mesh or animation pace previews; bounds every byte computation below 2^64.
constexpr std::uint64_t max_elements = std::uint64_t{1} << 31;

std::uint64_t component_bytes(int component_type) noexcept {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;  // INT (5124) is not an accessor component type in glTF 2.0
  }
}

// Columns and rows of an element (a vector is one column).
struct Shape {
  int columns = 0;
  int rows = 0;
};

Shape shape_of(int type) noexcept {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return {1, 1};
    case TINYGLTF_TYPE_VEC2: return {1, 2};
    case TINYGLTF_TYPE_VEC3: return {1, 3};
    case TINYGLTF_TYPE_VEC4: return {1, 4};
    case TINYGLTF_TYPE_MAT2: return {2, 2};
    case TINYGLTF_TYPE_MAT3: return {3, 3};
    case TINYGLTF_TYPE_MAT4: return {4, 4};
    default: return {};
  }
}

// Bytes from one column to the next: matrix columns start on 4-byte boundaries.
std::uint64_t column_stride(const tinygltf::Accessor& accessor) noexcept {
  const Shape shape = shape_of(accessor.type);
  const std::uint64_t bytes = component_bytes(accessor.componentType) * static_cast<std::uint64_t>(shape.rows);
  return shape.columns > 1 ? (bytes + 3) / 4 * 4 : bytes;
}

std::uint64_t element_bytes(const tinygltf::Accessor& accessor) noexcept {
  return column_stride(accessor) * static_cast<std::uint64_t>(shape_of(accessor.type).columns);
}

double read_component(const std::uint8_t* at, int component_type, bool normalized) noexcept {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      std::int8_t v;
      std::memcpy(&v, at, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *at / 255.0 : *at;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, at, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, at, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, at, 4);
      return v;
    }
    default: {
      float v;
      std::memcpy(&v, at, 4);
      return v;
    }
  }
}

// The bytes of `view` within its buffer, checked against the bytes the buffer has.
std::span<const std::uint8_t> view_bytes(const tinygltf::Model& model, int view_index, const std::string& where,
                                         const LoadContext& context) {
  if (view_index < 0 || static_cast<std::size_t>(view_index) >= model.bufferViews.size()) {
    context.fail(where,
                 fmt::format("buffer view {} does not exist (there are {})", view_index, model.bufferViews.size()));
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(view_index)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
    context.fail(pointer("bufferViews", static_cast<std::size_t>(view_index)), "its buffer does not exist");
  }
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
    context.fail(pointer("bufferViews", static_cast<std::size_t>(view_index)),
                 fmt::format("bytes {} to {} are past the end of buffer {} ({} bytes)", view.byteOffset,
                             view.byteOffset + view.byteLength, view.buffer, data.size()));
  }
  return {data.data() + view.byteOffset, view.byteLength};
}

// `count` items of `item_bytes`, `stride` apart, from `offset`, lie within `bytes`.
bool fits(std::uint64_t offset, std::uint64_t count, std::uint64_t stride, std::uint64_t item_bytes,
          std::size_t bytes) noexcept {
  if (offset > bytes || count == 0) return offset <= bytes;
  const std::uint64_t last_end = stride * (count - 1) + item_bytes;  // < 2^31 · 252 + 64: no overflow
  return last_end <= bytes - offset;
}

void check_accessor(const tinygltf::Model& model, std::size_t index, const LoadContext& context) {
  const tinygltf::Accessor& accessor = model.accessors[index];
  const std::string where = pointer("accessors", index);
  if (component_bytes(accessor.componentType) == 0) {
    context.fail(where + "/componentType",
                 fmt::format("{} is not a glTF 2.0 accessor component type (5120, 5121, 5122, 5123, 5125 or 5126)",
                             accessor.componentType));
  }
  if (shape_of(accessor.type).columns == 0) context.fail(where + "/type", "unknown accessor type");
  if (accessor.count < 1 || accessor.count > max_elements) {
    context.fail(where + "/count", fmt::format("expected 1 to {} elements, got {}", max_elements, accessor.count));
  }
  if (accessor.normalized && component_bytes(accessor.componentType) == 4) {
    context.fail(where + "/normalized", "only byte and short components may be normalized");
  }
  const std::uint64_t element = element_bytes(accessor);
  if (accessor.bufferView >= 0) {
    const std::span<const std::uint8_t> bytes = view_bytes(model, accessor.bufferView, where + "/bufferView", context);
    const std::uint64_t declared = model.bufferViews[static_cast<std::size_t>(accessor.bufferView)].byteStride;
    if (declared != 0 && declared < element) {
      context.fail(where,
                   fmt::format("its buffer view's byteStride {} is less than its {}-byte elements", declared, element));
    }
    const std::uint64_t stride = declared != 0 ? declared : element;
    if (!fits(accessor.byteOffset, accessor.count, stride, element, bytes.size())) {
      context.fail(
          where, fmt::format("{} elements of {} bytes, {} apart from byte {}, do not fit in buffer view {} "
                             "({} bytes)",
                             accessor.count, element, stride, accessor.byteOffset, accessor.bufferView, bytes.size()));
    }
  }
  if (!accessor.sparse.isSparse) return;
  const auto& sparse = accessor.sparse;
  const std::string at = where + "/sparse";
  if (sparse.count < 1 || static_cast<std::uint64_t>(sparse.count) > accessor.count) {
    context.fail(at + "/count", fmt::format("expected 1 to {} substitutions, got {}", accessor.count, sparse.count));
  }
  const std::uint64_t index_bytes = component_bytes(sparse.indices.componentType);
  if (sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
      sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT ||
      sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || index_bytes == 0) {
    context.fail(at + "/indices/componentType", "expected UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  }
  const auto count = static_cast<std::uint64_t>(sparse.count);
  const std::span<const std::uint8_t> indices =
      view_bytes(model, sparse.indices.bufferView, at + "/indices/bufferView", context);
  if (sparse.indices.byteOffset < 0 ||
      !fits(static_cast<std::uint64_t>(sparse.indices.byteOffset), count, index_bytes, index_bytes, indices.size())) {
    context.fail(at + "/indices", fmt::format("{} indices from byte {} do not fit in buffer view {} ({} bytes)", count,
                                              sparse.indices.byteOffset, sparse.indices.bufferView, indices.size()));
  }
  const std::span<const std::uint8_t> values =
      view_bytes(model, sparse.values.bufferView, at + "/values/bufferView", context);
  if (sparse.values.byteOffset < 0 ||
      !fits(static_cast<std::uint64_t>(sparse.values.byteOffset), count, element, element, values.size())) {
    context.fail(at + "/values",
                 fmt::format("{} values of {} bytes from byte {} do not fit in buffer view {} ({} bytes)", count,
                             element, sparse.values.byteOffset, sparse.values.bufferView, values.size()));
  }
  double previous = -1;
  for (std::uint64_t k = 0; k < count; ++k) {
    const double i = read_component(indices.data() + sparse.indices.byteOffset + k * index_bytes,
                                    sparse.indices.componentType, false);
    if (!(i > previous) || i >= static_cast<double>(accessor.count)) {
      context.fail(at + "/indices", fmt::format("index {} is {}: sparse indices must increase and stay below the "
                                                "accessor's count {}",
                                                k, i, accessor.count));
    }
    previous = i;
  }
}

}  // namespace

std::string type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return fmt::format("type {}", type);
  }
}

std::string format_name(ComponentFormat format) {
  std::string name;
  switch (format.component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: name = "BYTE"; break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: name = "UNSIGNED_BYTE"; break;
    case TINYGLTF_COMPONENT_TYPE_SHORT: name = "SHORT"; break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: name = "UNSIGNED_SHORT"; break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: name = "UNSIGNED_INT"; break;
    case TINYGLTF_COMPONENT_TYPE_FLOAT: name = "FLOAT"; break;
    default: name = std::to_string(format.component_type);
  }
  return format.normalized ? name + " (normalized)" : name;
}

AccessorReader::AccessorReader(const tinygltf::Model& model, const LoadContext& context)
    : model_(&model), context_(&context) {
  for (std::size_t i = 0; i < model.accessors.size(); ++i) check_accessor(model, i, context);
}

std::size_t AccessorReader::checked_index(int accessor, const std::string& used_at) const {
  if (accessor < 0 || static_cast<std::size_t>(accessor) >= model_->accessors.size()) {
    context_->fail(used_at,
                   fmt::format("accessor {} does not exist (there are {})", accessor, model_->accessors.size()));
  }
  return static_cast<std::size_t>(accessor);
}

std::size_t AccessorReader::count(int accessor, const std::string& used_at) const {
  return model_->accessors[checked_index(accessor, used_at)].count;
}

int AccessorReader::type(int accessor, const std::string& used_at) const {
  return model_->accessors[checked_index(accessor, used_at)].type;
}

std::vector<double> AccessorReader::numbers(int accessor_index, const std::string& used_at, int type,
                                            std::initializer_list<ComponentFormat> formats) const {
  const std::size_t index = checked_index(accessor_index, used_at);
  const tinygltf::Accessor& accessor = model_->accessors[index];
  const std::string where = pointer("accessors", index);
  if (accessor.type != type) {
    context_->fail(where,
                   fmt::format("used at {} as {}, but it is {}", used_at, type_name(type), type_name(accessor.type)));
  }
  const ComponentFormat format{accessor.componentType, accessor.normalized};
  if (formats.size() > 0 && std::none_of(formats.begin(), formats.end(), [&](ComponentFormat allowed) {
        return allowed.component_type == format.component_type && allowed.normalized == format.normalized;
      })) {
    std::vector<std::string> names;
    for (const ComponentFormat allowed : formats) names.push_back(format_name(allowed));
    context_->fail(where, fmt::format("used at {} as {}, but its components are {}", used_at, fmt::join(names, " or "),
                                      format_name(format)));
  }
  const Shape shape = shape_of(accessor.type);
  const std::size_t per_element = static_cast<std::size_t>(shape.columns * shape.rows);
  const std::uint64_t size = component_bytes(accessor.componentType);
  const std::uint64_t columns = column_stride(accessor);
  const std::uint64_t element = element_bytes(accessor);
  const std::vector<std::uint8_t> packed = packed_elements(accessor_index, used_at);
  std::vector<double> result(accessor.count * per_element, 0.0);
  for (std::size_t e = 0; e < accessor.count; ++e) {
    const std::uint8_t* at = packed.data() + e * element;
    for (int c = 0; c < shape.columns; ++c) {
      for (int r = 0; r < shape.rows; ++r) {
        result[e * per_element + static_cast<std::size_t>(c * shape.rows + r)] =
            read_component(at + static_cast<std::uint64_t>(c) * columns + static_cast<std::uint64_t>(r) * size,
                           accessor.componentType, accessor.normalized);
      }
    }
  }
  if (accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
    for (std::size_t i = 0; i < result.size(); ++i) {
      if (!std::isfinite(result[i])) {
        context_->fail(where, fmt::format("element {} is not finite ({})", i / per_element, result[i]));
      }
    }
  }
  return result;
}

std::vector<std::uint8_t> AccessorReader::packed_elements(int accessor_index, const std::string& used_at) const {
  const std::size_t index = checked_index(accessor_index, used_at);
  const tinygltf::Accessor& accessor = model_->accessors[index];
  const std::string where = pointer("accessors", index);
  const std::uint64_t element = element_bytes(accessor);
  std::vector<std::uint8_t> packed(accessor.count * element, 0);  // no buffer view: zeros (glTF 3.6.2.3)
  if (accessor.bufferView >= 0) {
    // check_accessor() saw every element inside the view.
    const std::span<const std::uint8_t> bytes = view_bytes(*model_, accessor.bufferView, where, *context_);
    const std::uint64_t declared = model_->bufferViews[static_cast<std::size_t>(accessor.bufferView)].byteStride;
    const std::uint64_t stride = declared != 0 ? declared : element;
    for (std::size_t e = 0; e < accessor.count; ++e)
      std::memcpy(packed.data() + e * element, bytes.data() + accessor.byteOffset + e * stride, element);
  }
  if (accessor.sparse.isSparse) {
    // check_accessor() saw the indices increasing below the count, and the values inside their view.
    const auto& sparse = accessor.sparse;
    const std::span<const std::uint8_t> indices = view_bytes(*model_, sparse.indices.bufferView, where, *context_);
    const std::span<const std::uint8_t> values = view_bytes(*model_, sparse.values.bufferView, where, *context_);
    const std::uint64_t index_bytes = component_bytes(sparse.indices.componentType);
    for (std::uint64_t k = 0; k < static_cast<std::uint64_t>(sparse.count); ++k) {
      const auto e = static_cast<std::size_t>(read_component(
          indices.data() + sparse.indices.byteOffset + k * index_bytes, sparse.indices.componentType, false));
      std::memcpy(packed.data() + e * element, values.data() + sparse.values.byteOffset + k * element, element);
    }
  }
  return packed;
}

std::span<const std::uint8_t> AccessorReader::view(int view_index, const std::string& used_at) const {
  return view_bytes(*model_, view_index, used_at, *context_);
}

std::vector<std::uint32_t> AccessorReader::unsigned_integers(int accessor, const std::string& used_at, int type) const {
  const std::vector<double> values = numbers(accessor, used_at, type,
                                             {{TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, false},
                                              {TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, false},
                                              {TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, false}});
  std::vector<std::uint32_t> result(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) result[i] = static_cast<std::uint32_t>(values[i]);
  return result;
}

}  // namespace pace::gltf
