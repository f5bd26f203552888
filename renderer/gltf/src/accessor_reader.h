#pragma once
// Accessors read by pace itself, never by tinygltf: every accessor checked against its buffer view
// and buffer (with overflow-safe arithmetic) before a byte is read, then converted element by
// element — any component type, normalised integers per the spec, byteStride, matrix column
// padding, sparse substitution. Internal to pace_gltf.

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "load_context.h"

namespace pace::gltf {

// A component type of glTF (TINYGLTF_COMPONENT_TYPE_*) and whether it is normalised.
struct ComponentFormat {
  int component_type;
  bool normalized;
};

inline constexpr ComponentFormat float32{TINYGLTF_COMPONENT_TYPE_FLOAT, false};
inline constexpr ComponentFormat unorm8{TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, true};
inline constexpr ComponentFormat unorm16{TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, true};
inline constexpr ComponentFormat snorm8{TINYGLTF_COMPONENT_TYPE_BYTE, true};
inline constexpr ComponentFormat snorm16{TINYGLTF_COMPONENT_TYPE_SHORT, true};

class AccessorReader {
 public:
  // Checks every accessor of the model: component and element types, counts, the byte ranges of
  // its elements and of its sparse indices and values within their views and buffers, sparse
  // indices increasing and within the count. Throws AssetError at "/accessors/i".
  AccessorReader(const tinygltf::Model& model, const LoadContext& context);

  // The accessor's elements as numbers, all components of each in turn (matrices column by
  // column): floats as they are, normalised integers mapped to [0, 1] or [-1, 1] (the spec's
  // formulas), other integers as their values. `formats` lists the component formats allowed
  // (empty: any). Throws AssetError at `used_at` (where the file uses it) if the index is out of
  // range, or at the accessor if its type is not `type` or its format not allowed, or if a float
  // is not finite.
  std::vector<double> numbers(int accessor, const std::string& used_at, int type,
                              std::initializer_list<ComponentFormat> formats = {}) const;

  // The accessor's elements as glTF lays each out (components in its type, matrix columns padded
  // to 4 bytes), packed one after another: its buffer view's bytes through byteStride, zeros
  // without a view, sparse substitutions applied. Throws AssetError at `used_at` if the index is
  // out of range.
  std::vector<std::uint8_t> packed_elements(int accessor, const std::string& used_at) const;

  // The bytes of buffer view `view` (an image's), checked against its buffer. Throws AssetError at
  // `used_at` if the view does not exist, at the view if its bytes are past its buffer's end.
  std::span<const std::uint8_t> view(int view, const std::string& used_at) const;

  // Unsigned integers (indices, joints): component type unsigned byte, short or int, not normalised.
  std::vector<std::uint32_t> unsigned_integers(int accessor, const std::string& used_at, int type) const;

  // The element count and type (TINYGLTF_TYPE_*) of an accessor.
  std::size_t count(int accessor, const std::string& used_at) const;
  int type(int accessor, const std::string& used_at) const;

  // Checks that `accessor` indexes the accessors; returns it as an index.
  std::size_t checked_index(int accessor, const std::string& used_at) const;

 private:
  const tinygltf::Model* model_;
  const LoadContext* context_;
};

// "VEC3", "UNSIGNED_SHORT (normalized)" for messages.
std::string type_name(int type);
std::string format_name(ComponentFormat format);

}  // namespace pace::gltf
