#pragma once
// glTF assets built by the scene tests and read as scenes.

#include <string>

#include "gltf_builder.h"
#include "pace/gltf/gltf_loader.h"
#include "pace/scene/asset_scene.h"

namespace pace::test {

using pace::test::GltfBuilder;

inline scene::Scene asset_scene(const GltfBuilder& builder, const scene::AssetOptions& options = {}) {
  const std::string text = builder.gltf_with_data_uri();
  gltf::LoadOptions load;
  load.fps = options.fps.value_or(24);
  load.read_external_files = false;
  const gltf::Asset asset =
      gltf::parse_gltf(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()), "test.gltf", load);
  return scene::scene_from_asset(asset, options);
}

// A node in the builder's default scene (a root unless `parent`), its index.
inline int add_node(GltfBuilder& b, const nlohmann::json& node, int parent = -1) {
  const int index = b.add("nodes", node);
  if (parent >= 0) {
    b.document["nodes"][parent]["children"].push_back(index);
  } else {
    if (!b.document.contains("scenes"))
      b.document["scenes"] = nlohmann::json::array({{{"nodes", nlohmann::json::array()}}});
    b.document["scenes"][0]["nodes"].push_back(index);
  }
  return index;
}

// An animation of one channel: `path` of `node` keyed at `times` (seconds) with `values`.
inline void animate(GltfBuilder& b, int node, const std::string& path, const std::vector<float>& times,
                    const std::vector<float>& values, const std::string& interpolation = "LINEAR",
                    const std::string& type = "VEC3", const std::string& name = "") {
  const int input = b.floats(times, "SCALAR");
  const int output = b.floats(values, type);
  b.add("animations", {{"name", name},
                       {"channels", {{{"sampler", 0}, {"target", {{"node", node}, {"path", path}}}}}},
                       {"samplers", {{{"input", input}, {"output", output}, {"interpolation", interpolation}}}}});
}

inline std::size_t object_named(const scene::Scene& scene, const std::string& name) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].name == name) return i;
  throw std::invalid_argument("no object " + name);
}

}  // namespace pace::test
