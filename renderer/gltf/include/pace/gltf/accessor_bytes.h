#pragma once
// An asset's accessors and image views as bytes, for tools that copy them into another file (pace
// export): read through pace_gltf's own checked accessor reader — every accessor checked against
// its buffer view and buffer before a byte is read — never by pointer arithmetic of their own.
// Including this header needs tinygltf (link TinyGLTF::TinyGLTF).

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace pace::gltf {

class AccessorBytes {
 public:
  // Checks every accessor of `model` (read from `file`, as messages name it). Throws AssetError at
  // "/accessors/i" for one that does not fit its view and buffer. `model` must outlive this.
  AccessorBytes(const tinygltf::Model& model, const std::string& file);
  ~AccessorBytes();
  AccessorBytes(AccessorBytes&&) noexcept;
  AccessorBytes& operator=(AccessorBytes&&) noexcept;

  // The accessor's elements packed one after another, each as glTF lays it out (its component
  // type; matrix columns padded to 4 bytes): byteStride undone, zeros without a buffer view,
  // sparse substitutions applied. Throws AssetError at `used_at` for an index out of range.
  [[nodiscard]] std::vector<std::uint8_t> elements(int accessor, const std::string& used_at) const;

  // The bytes of buffer view `view` (an image's). Throws AssetError at `used_at` if it does not
  // exist, at the view if it runs past its buffer.
  [[nodiscard]] std::span<const std::uint8_t> view(int view, const std::string& used_at) const;

 private:
  struct Checked;
  std::unique_ptr<Checked> checked_;
};

}  // namespace pace::gltf
