#pragma once
// Small glTF 2.0 files built by tests: a JSON document and one binary buffer, written as a .gltf
// with the buffer in a data: URI, as a .gltf beside a .bin, or as a .glb. The tests spell out every
// accessor themselves, so that what the loader reads is known by construction.

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scratch_directory.h"

namespace pace::test {

inline std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t chunk = std::uint32_t(bytes[i]) << 16 | (i + 1 < bytes.size() ? bytes[i + 1] << 8 : 0) |
                                (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    out += alphabet[chunk >> 18 & 63];
    out += alphabet[chunk >> 12 & 63];
    out += i + 1 < bytes.size() ? alphabet[chunk >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? alphabet[chunk & 63] : '=';
  }
  return out;
}

// glTF component types.
enum Component : int { i8 = 5120, u8 = 5121, i16 = 5122, u16 = 5123, u32 = 5125, f32 = 5126 };

class GltfBuilder {
 public:
  nlohmann::json document = {{"asset", {{"version", "2.0"}}}};

  // Appends bytes to the buffer at a 4-byte boundary; returns their offset.
  std::size_t append(const void* data, std::size_t size) {
    while (bin_.size() % 4 != 0) bin_.push_back(0);
    const std::size_t offset = bin_.size();
    bin_.resize(offset + size);
    std::memcpy(bin_.data() + offset, data, size);
    return offset;
  }

  // A buffer view over `values`; returns its index.
  template <class T>
  int view(const std::vector<T>& values, int stride = 0) {
    const std::size_t offset = append(values.data(), values.size() * sizeof(T));
    nlohmann::json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(T)}};
    if (stride != 0) v["byteStride"] = stride;
    return add("bufferViews", v);
  }

  // An accessor; returns its index. `extra` is merged in (normalized, byteOffset, sparse, min, max).
  int accessor(int view_index, int component, std::size_t count, const std::string& type,
               const nlohmann::json& extra = nlohmann::json::object()) {
    nlohmann::json a = {{"componentType", component}, {"count", count}, {"type", type}};
    if (view_index >= 0) a["bufferView"] = view_index;
    a.update(extra);
    return add("accessors", a);
  }

  // Float data in a view of its own.
  int floats(const std::vector<float>& values, const std::string& type,
             const nlohmann::json& extra = nlohmann::json::object()) {
    const std::size_t per = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
    return accessor(view(values), f32, values.size() / per, type, extra);
  }

  int add(const std::string& array, const nlohmann::json& value) {
    document[array].push_back(value);
    return static_cast<int>(document[array].size()) - 1;
  }

  const std::vector<std::uint8_t>& bin() const noexcept { return bin_; }

  // The document with the buffer declared (as `uri`, or with none for a .glb).
  nlohmann::json finished(const std::string& uri) const {
    nlohmann::json d = document;
    if (!bin_.empty()) {
      d["buffers"] = nlohmann::json::array({{{"byteLength", bin_.size()}}});
      if (!uri.empty()) d["buffers"][0]["uri"] = uri;
    }
    return d;
  }

  std::string gltf_with_data_uri() const {
    return finished(bin_.empty() ? "" : "data:application/octet-stream;base64," + base64(bin_)).dump();
  }

  // A .gltf and `bin_name` beside it.
  void write_gltf(const std::string& path, const std::string& bin_name) const {
    write_text(path, finished(bin_name).dump());
    const std::string bin_path = (std::filesystem::path(path).parent_path() / bin_name).string();
    write_bytes(bin_path, bin_);
  }

  std::vector<std::uint8_t> glb() const {
    std::string json = finished("").dump();
    while (json.size() % 4 != 0) json += ' ';
    std::vector<std::uint8_t> bin = bin_;
    while (bin.size() % 4 != 0) bin.push_back(0);
    std::vector<std::uint8_t> out;
    const auto u32 = [&](std::uint32_t x) {
      for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(x >> (8 * i)));
    };
    u32(0x46546C67);  // "glTF"
    u32(2);
    u32(static_cast<std::uint32_t>(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size())));
    u32(static_cast<std::uint32_t>(json.size()));
    u32(0x4E4F534A);
    out.insert(out.end(), json.begin(), json.end());
    if (!bin.empty()) {
      u32(static_cast<std::uint32_t>(bin.size()));
      u32(0x004E4942);
      out.insert(out.end(), bin.begin(), bin.end());
    }
    return out;
  }

  static void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }

 private:
  std::vector<std::uint8_t> bin_;
};

}  // namespace pace::test
