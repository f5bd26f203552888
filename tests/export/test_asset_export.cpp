// What the export holds of a scene's glTF assets (docs/gltf-export.md, "Scenes with glTF assets"):
// meshes, skins, morph targets, materials and images as the asset files have them, and the asset's
// nodes under the object that places it. Expected values come from the asset files themselves, read
// here with tinygltf's parser and compared value by value (accessor_values below, not the exporter's
// copy); motion is checked by three.js (three_playback.sh).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <map>
#include <string>

#include "gltf_reading.h"
#include "pace/export/gltf_export.h"
#include "pace/scene/scene_loader.h"

using namespace pace;

namespace {

using EncodedImages = std::map<int, std::vector<unsigned char>>;

// The asset file as tinygltf reads it, images left encoded: their bytes, as tinygltf hands them to
// an image loader, in `images` when given.
tinygltf::Model read_asset(const std::string& path, EncodedImages* images = nullptr) {
  tinygltf::TinyGLTF loader;
  EncodedImages ignored;
  loader.SetImageLoader(
      [](tinygltf::Image*, const int index, std::string*, std::string*, int, int, const unsigned char* bytes, int size,
         void* user) {
        (*static_cast<EncodedImages*>(user))[index].assign(bytes, bytes + size);
        return true;
      },
      images != nullptr ? images : &ignored);
  tinygltf::Model model;
  std::string error, warning;
  const bool binary = path.ends_with(".glb");
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, path)
                         : loader.LoadASCIIFromFile(&model, &error, &warning, path);
  if (!ok) throw std::runtime_error(path + ": " + error);
  return model;
}

tinygltf::Model exported(const std::string& scene_path) {
  return test::read_gltf(exporter::export_gltf(scene::load_scene(scene_path), exporter::GltfContainer::binary).bytes);
}

// One component of `type` at p, as a number.
double component_at(const unsigned char* p, int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: throw std::runtime_error("component type not read by this test");
  }
}

const unsigned char* view_start(const tinygltf::Model& model, int view, std::size_t offset) {
  const tinygltf::BufferView& v = model.bufferViews.at(static_cast<std::size_t>(view));
  return &model.buffers.at(static_cast<std::size_t>(v.buffer)).data.at(v.byteOffset + offset);
}

// Every component of an accessor as a number, whatever its component type, honouring byteStride,
// an accessor without a buffer view (zeros) and sparse substitution (glTF 2.0 § 3.6.2.3).
std::vector<double> accessor_values(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& accessor = model.accessors.at(static_cast<std::size_t>(index));
  const auto width =
      static_cast<std::size_t>(tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type)));
  const auto size =
      static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType)));
  std::vector<double> out(accessor.count * width, 0.0);
  if (accessor.bufferView >= 0) {
    const tinygltf::BufferView& view = model.bufferViews.at(static_cast<std::size_t>(accessor.bufferView));
    const std::size_t stride = view.byteStride ? view.byteStride : size * width;
    const unsigned char* first = view_start(model, accessor.bufferView, accessor.byteOffset);
    for (std::size_t i = 0; i < accessor.count; ++i)
      for (std::size_t c = 0; c < width; ++c)
        out[i * width + c] = component_at(first + i * stride + c * size, accessor.componentType);
  }
  if (accessor.sparse.isSparse) {
    const auto& sparse = accessor.sparse;
    const auto index_size = static_cast<std::size_t>(
        tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(sparse.indices.componentType)));
    const unsigned char* indices =
        view_start(model, sparse.indices.bufferView, static_cast<std::size_t>(sparse.indices.byteOffset));
    const unsigned char* values =
        view_start(model, sparse.values.bufferView, static_cast<std::size_t>(sparse.values.byteOffset));
    for (std::size_t k = 0; k < static_cast<std::size_t>(sparse.count); ++k) {
      const auto i = static_cast<std::size_t>(component_at(indices + k * index_size, sparse.indices.componentType));
      for (std::size_t c = 0; c < width; ++c)
        out.at(i * width + c) = component_at(values + (k * width + c) * size, accessor.componentType);
    }
  }
  return out;
}

const tinygltf::Mesh& mesh_named(const tinygltf::Model& model, const std::string& name) {
  const auto found =
      std::find_if(model.meshes.begin(), model.meshes.end(), [&](const tinygltf::Mesh& m) { return m.name == name; });
  REQUIRE(found != model.meshes.end());
  return *found;
}

int node_named(const tinygltf::Model& model, const std::string& name) {
  for (std::size_t i = 0; i < model.nodes.size(); ++i)
    if (model.nodes[i].name == name) return static_cast<int>(i);
  FAIL("no node named " << name);
  return -1;
}

void check_same_primitives(const tinygltf::Model& original, const tinygltf::Mesh& from, const tinygltf::Model& out,
                           const tinygltf::Mesh& to) {
  REQUIRE(to.primitives.size() == from.primitives.size());
  CHECK(to.weights == from.weights);
  for (std::size_t p = 0; p < from.primitives.size(); ++p) {
    const tinygltf::Primitive& a = from.primitives[p];
    const tinygltf::Primitive& b = to.primitives[p];
    REQUIRE(b.attributes.size() == a.attributes.size());
    for (const auto& [name, accessor] : a.attributes) {
      INFO(from.name << " primitive " << p << " " << name);
      REQUIRE(b.attributes.contains(name));
      CHECK(accessor_values(out, b.attributes.at(name)) == accessor_values(original, accessor));
    }
    CHECK(accessor_values(out, b.indices) == accessor_values(original, a.indices));
    REQUIRE(b.targets.size() == a.targets.size());
    for (std::size_t t = 0; t < a.targets.size(); ++t) {
      for (const auto& [name, accessor] : a.targets[t]) {
        INFO(from.name << " target " << t << " " << name);
        CHECK(accessor_values(out, b.targets[t].at(name)) == accessor_values(original, accessor));
      }
    }
  }
}

}  // namespace

TEST_CASE("an asset's skinned mesh stays skinned: the file's joints, inverse bind matrices, joints and weights",
          "[export][asset]") {
  const std::string path = PACE_SOURCE_DIR "/tests/gltf/assets/skin.glb";
  const tinygltf::Model original = read_asset(path);
  const tinygltf::Model out = exported(path);
  REQUIRE(out.skins.size() == 1);
  const tinygltf::Skin& skin = original.skins[0];
  std::vector<std::string> joints, written;
  for (const int j : skin.joints) joints.push_back(original.nodes[static_cast<std::size_t>(j)].name);
  for (const int j : out.skins[0].joints) written.push_back(out.nodes[static_cast<std::size_t>(j)].name);
  CHECK(written == joints);
  CHECK(accessor_values(out, out.skins[0].inverseBindMatrices) == accessor_values(original, skin.inverseBindMatrices));
  // The skinned node carries the skin and the file's mesh, every attribute as the file has it.
  const tinygltf::Node& node = out.nodes[static_cast<std::size_t>(node_named(out, "limb_mesh"))];
  CHECK(node.skin == 0);
  REQUIRE(node.mesh >= 0);
  check_same_primitives(original, mesh_named(original, "limb"), out, out.meshes[static_cast<std::size_t>(node.mesh)]);
  // Its KHR light is on its node (pace lights an asset shown alone with its lights).
  CHECK(out.nodes[static_cast<std::size_t>(node_named(out, "lamp"))].extensions.contains("KHR_lights_punctual"));
}

TEST_CASE("an asset's morph targets and mesh weights are the file's", "[export][asset]") {
  const std::string path = PACE_SOURCE_DIR "/tests/gltf/assets/morph.gltf";
  const tinygltf::Model original = read_asset(path);
  const tinygltf::Model out = exported(path);
  int with_targets = 0;
  for (const tinygltf::Mesh& mesh : original.meshes) {
    INFO(mesh.name);
    check_same_primitives(original, mesh, out, mesh_named(out, mesh.name));
    with_targets += mesh.primitives.front().targets.empty() ? 0 : 1;
  }
  CHECK(with_targets >= 1);  // blob, shared by the step, linear and cubic nodes
}

TEST_CASE("an asset's materials keep their textures, samplers and image bytes", "[export][asset]") {
  const std::string path = PACE_SOURCE_DIR "/tests/gltf/assets/textured.gltf";
  EncodedImages encoded;
  const tinygltf::Model original = read_asset(path, &encoded);
  const tinygltf::Model out = exported(path);
  REQUIRE(out.images.size() == original.images.size());
  for (const tinygltf::Material& material : original.materials) {
    INFO(material.name);
    const auto found = std::find_if(out.materials.begin(), out.materials.end(),
                                    [&](const tinygltf::Material& m) { return m.name == material.name; });
    REQUIRE(found != out.materials.end());
    CHECK(found->alphaMode == material.alphaMode);
    CHECK(found->doubleSided == material.doubleSided);
    CHECK(found->pbrMetallicRoughness.baseColorFactor == material.pbrMetallicRoughness.baseColorFactor);
    CHECK(found->emissiveFactor == material.emissiveFactor);
    const int texture = material.pbrMetallicRoughness.baseColorTexture.index;
    REQUIRE((found->pbrMetallicRoughness.baseColorTexture.index >= 0) == (texture >= 0));
    if (texture < 0) continue;
    const tinygltf::Texture& in = original.textures[static_cast<std::size_t>(texture)];
    const tinygltf::Texture& written =
        out.textures[static_cast<std::size_t>(found->pbrMetallicRoughness.baseColorTexture.index)];
    if (in.sampler >= 0) {
      CHECK(out.samplers[static_cast<std::size_t>(written.sampler)].magFilter ==
            original.samplers[static_cast<std::size_t>(in.sampler)].magFilter);
      CHECK(out.samplers[static_cast<std::size_t>(written.sampler)].wrapS ==
            original.samplers[static_cast<std::size_t>(in.sampler)].wrapS);
    }
    // The exported image is in the buffer; its bytes are the file's encoded image.
    const tinygltf::Image& image = out.images[static_cast<std::size_t>(written.source)];
    const tinygltf::BufferView& view = out.bufferViews[static_cast<std::size_t>(image.bufferView)];
    const auto& data = out.buffers[0].data;
    const std::vector<unsigned char> bytes(
        data.begin() + static_cast<std::ptrdiff_t>(view.byteOffset),
        data.begin() + static_cast<std::ptrdiff_t>(view.byteOffset + view.byteLength));
    REQUIRE(encoded.contains(in.source));
    CHECK(bytes == encoded.at(in.source));
    CHECK(image.mimeType == "image/png");
  }
}

TEST_CASE("a placed asset's nodes hang below the object that places it, named <object>/<node>", "[export][asset]") {
  const std::string path = PACE_SOURCE_DIR "/scenes/gltf_assets.json";
  const tinygltf::Model original = read_asset(PACE_SOURCE_DIR "/scenes/assets/limb.glb");
  const tinygltf::Model out = exported(path);
  const tinygltf::Node& limb = out.nodes[static_cast<std::size_t>(node_named(out, "limb"))];
  std::vector<std::string> children, roots;
  for (const int child : limb.children) children.push_back(out.nodes[static_cast<std::size_t>(child)].name);
  for (const int root : original.scenes[0].nodes)
    roots.push_back("limb/" + original.nodes[static_cast<std::size_t>(root)].name);
  std::sort(children.begin(), children.end());
  std::sort(roots.begin(), roots.end());
  CHECK(children == roots);
  CHECK(limb.mesh == -1);  // the placing object is a transform alone
  CHECK(out.skins.size() == original.skins.size());
  // Nothing of the asset is a root of the scene.
  for (const int root : out.scenes[0].nodes)
    CHECK(out.nodes[static_cast<std::size_t>(root)].name.find('/') == std::string::npos);
}

TEST_CASE("an asset placed twice shares its mesh, and each placement has its own skin on its own joints",
          "[export][asset]") {
  const tinygltf::Model original = read_asset(PACE_SOURCE_DIR "/scenes/assets/limb.glb");
  const tinygltf::Model out = exported(PACE_SOURCE_DIR "/tests/export/scenes/two_limbs.json");
  CHECK(out.meshes.size() == original.meshes.size());
  REQUIRE(out.skins.size() == 2 * original.skins.size());
  for (std::size_t s = 0; s < out.skins.size(); ++s) {
    const std::string placement = s == 0 ? "left/" : "right/";
    INFO("skin " << s);
    for (const int joint : out.skins[s].joints)
      CHECK(out.nodes[static_cast<std::size_t>(joint)].name.starts_with(placement));
  }
  // The skinned node of each placement names its own skin.
  int skinned = 0;
  for (const tinygltf::Node& node : out.nodes) {
    if (node.skin < 0) continue;
    ++skinned;
    const std::string placement = node.name.substr(0, node.name.find('/') + 1);
    CHECK(
        out.nodes[static_cast<std::size_t>(out.skins[static_cast<std::size_t>(node.skin)].joints[0])].name.starts_with(
            placement));
  }
  CHECK(skinned == 2);
}
