#pragma once
// Shared by the glTF loader tests: loading a built document, and the usual small pieces.

#include <string>
#include <vector>

#include "gltf_builder.h"
#include "pace/gltf/gltf_loader.h"

namespace pace::gltf::test {

using pace::test::GltfBuilder;

inline Asset load_text(const std::string& text, const std::string& file = "memory.gltf", double fps = 24) {
  LoadOptions options;
  options.fps = fps;
  options.read_external_files = false;
  return parse_gltf(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()), file, options);
}

inline Asset load(const GltfBuilder& builder, double fps = 24) {
  return load_text(builder.gltf_with_data_uri(), "memory.gltf", fps);
}

// A mesh of one primitive with these attributes (name -> accessor), in a node of the default scene.
inline int add_mesh_node(GltfBuilder& b, const nlohmann::json& primitive, const std::string& node_name = "shape") {
  const int mesh = b.add("meshes", {{"primitives", nlohmann::json::array({primitive})}});
  const int node = b.add("nodes", {{"name", node_name}, {"mesh", mesh}});
  if (!b.document.contains("scenes"))
    b.document["scenes"] = nlohmann::json::array({{{"nodes", nlohmann::json::array()}}});
  b.document["scenes"][0]["nodes"].push_back(node);
  b.document["scene"] = 0;
  return node;
}

// One triangle in z = 0: (0,0,0), (1,0,0), (0,1,0).
inline int add_triangle(GltfBuilder& b) {
  const int positions = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  return add_mesh_node(b, {{"attributes", {{"POSITION", positions}}}});
}

// A 2x2 RGBA PNG: red, half-transparent green / blue, transparent grey 188.
inline const std::string tiny_png_base64 =
    "iVBORw0KGgoAAAANSUhEUgAAAAIAAAACCAYAAABytg0kAAAAGElEQVR4nGP4z8DwHwgbGID0/z179jAAAEF4B7Cj4GXBAAAAAElFTkSuQmCC";

// The message of the AssetError `load` throws ("" when it throws none).
template <class Load>
std::string error_of(Load&& load) {
  try {
    load();
  } catch (const AssetError& e) {
    return e.what();
  }
  return "";
}

}  // namespace pace::gltf::test
