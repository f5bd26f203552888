#include "asset_export.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <fmt/core.h>

#include "pace/gltf/image_format.h"

namespace pace::exporter {
namespace {

constexpr int no_target = 0;

bool lists(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::size_t round_up4(std::size_t n) noexcept { return (n + 3) / 4 * 4; }

// min and max of a float VEC3 (POSITION needs them; a file may leave them out).
void float_bounds(const std::vector<unsigned char>& bytes, std::size_t stride, std::size_t count,
                  tinygltf::Accessor& accessor) {
  std::vector<double> low(3, std::numeric_limits<double>::infinity()), high(3, -low[0]);
  for (std::size_t i = 0; i < count; ++i) {
    float v[3];
    std::memcpy(v, bytes.data() + i * stride, sizeof v);
    for (std::size_t c = 0; c < 3; ++c) {
      low[c] = std::min(low[c], static_cast<double>(v[c]));
      high[c] = std::max(high[c], static_cast<double>(v[c]));
    }
  }
  accessor.minValues = low;
  accessor.maxValues = high;
}

}  // namespace

AssetExport::AssetExport(const scene::Scene& scene, tinygltf::Model& model, GltfBuffer& buffer,
                         std::vector<std::string>& notes)
    : scene_(scene), model_(model), buffer_(buffer), notes_(notes), object_node_(scene.objects.size()) {
  if (scene.from_asset) {
    add_source(scene.file, "");
    return;
  }
  for (const scene::SceneObject& object : scene.objects)
    if (!object.from_asset && !object.shape.asset_file.empty()) add_source(object.shape.asset_file, object.name + "/");
}

AssetExport::~AssetExport() = default;

void AssetExport::note_once(std::string line) {
  if (!lists(notes_, line)) notes_.push_back(std::move(line));
}

void AssetExport::add_source(const std::string& file, const std::string& prefix) {
  const auto same_file = [&](const std::unique_ptr<Source>& source) { return source->file.asset.file == file; };
  std::size_t source_index =
      static_cast<std::size_t>(std::find_if(sources_.begin(), sources_.end(), same_file) - sources_.begin());
  if (source_index == sources_.size()) {
    auto source = std::make_unique<Source>();
    source->file = gltf::load_editable_gltf(file, {.fps = scene_.fps});
    source->bytes.emplace(source->file.model, file);
    quantized_ = quantized_ || lists(source->file.model.extensionsUsed, "KHR_mesh_quantization");
    sources_.push_back(std::move(source));
  }
  const std::size_t placement = placement_source_.size();
  placement_source_.push_back(source_index);
  const gltf::Asset& asset = sources_[source_index]->file.asset;
  std::map<std::string, std::size_t> object_by_name;
  for (std::size_t i = 0; i < scene_.objects.size(); ++i) object_by_name[scene_.objects[i].name] = i;
  for (std::size_t n = 0; n < asset.nodes.size(); ++n) {
    const auto found = object_by_name.find(prefix + asset.nodes[n].object_name);
    if (found == object_by_name.end() || !scene_.objects[found->second].from_asset) continue;
    object_node_[found->second] = NodeOf{source_index, placement, n};
    const gltf::Node& node = asset.nodes[n];
    const bool scene_camera = scene_.camera.node == found->second;
    if (node.camera && !scene_camera) {
      note_once(fmt::format("{}: camera of node \"{}\" not written: pace renders through the scene's camera only", file,
                            node.object_name));
    }
    const bool lit = std::any_of(scene_.node_lights.begin(), scene_.node_lights.end(),
                                 [&](const scene::NodeLight& light) { return light.object == found->second; });
    if (node.light && !lit) {
      note_once(fmt::format("{}: the light of node \"{}\" not written: pace does not light this scene with it", file,
                            node.object_name));
    }
  }
}

int AssetExport::copy_accessor(Source& source, int index, int target) {
  if (const auto found = source.accessors.find({index, target}); found != source.accessors.end()) return found->second;
  const tinygltf::Accessor& accessor = source.file.model.accessors[static_cast<std::size_t>(index)];
  // Packed elements through pace_gltf's checked reader: views, strides and sparse data resolved.
  const std::vector<std::uint8_t> packed = source.bytes->elements(index, fmt::format("/accessors/{}", index));
  const std::size_t count = accessor.count;
  const std::size_t element = packed.size() / count;
  // Vertex attributes start every element on a 4-byte boundary; other data is packed.
  const std::size_t stride = target == TINYGLTF_TARGET_ARRAY_BUFFER ? round_up4(element) : element;
  std::vector<unsigned char> bytes(count * stride, 0);
  for (std::size_t i = 0; i < count; ++i) std::memcpy(&bytes[i * stride], &packed[i * element], element);
  tinygltf::Accessor out;
  out.name = accessor.name;
  out.componentType = accessor.componentType;
  out.normalized = accessor.normalized;
  out.type = accessor.type;
  out.count = count;
  out.minValues = accessor.minValues;
  out.maxValues = accessor.maxValues;
  out.bufferView = buffer_.add_elements(bytes, stride != element ? static_cast<int>(stride) : 0, target);
  const bool positions = target == TINYGLTF_TARGET_ARRAY_BUFFER && accessor.type == TINYGLTF_TYPE_VEC3 &&
                         accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
  if (positions && out.minValues.empty() && count > 0) float_bounds(bytes, stride, count, out);
  model_.accessors.push_back(std::move(out));
  const int result = static_cast<int>(model_.accessors.size() - 1);
  source.accessors[{index, target}] = result;
  return result;
}

int AssetExport::copy_image(Source& source, int index) {
  if (const auto found = source.images.find(index); found != source.images.end()) return found->second;
  const tinygltf::Model& in = source.file.model;
  const tinygltf::Image& image = in.images[static_cast<std::size_t>(index)];
  std::span<const unsigned char> bytes;
  if (image.bufferView >= 0) {
    bytes = source.bytes->view(image.bufferView, fmt::format("/images/{}/bufferView", index));
  } else {
    bytes = source.file.encoded_images.at(index);
  }
  tinygltf::Image out;
  out.name = image.name;
  out.mimeType = image.mimeType;
  if (out.mimeType.empty()) {
    // The loader decoded it, so it is a PNG or (anything else) a JPEG.
    out.mimeType = gltf::is_png(bytes) ? "image/png" : "image/jpeg";
  }
  out.bufferView = buffer_.add_bytes(bytes);
  model_.images.push_back(std::move(out));
  return source.images[index] = static_cast<int>(model_.images.size() - 1);
}

int AssetExport::copy_texture(Source& source, int index) {
  if (const auto found = source.textures.find(index); found != source.textures.end()) return found->second;
  const tinygltf::Model& in = source.file.model;
  const tinygltf::Texture& texture = in.textures[static_cast<std::size_t>(index)];
  tinygltf::Texture out;
  out.name = texture.name;
  if (texture.source >= 0) out.source = copy_image(source, texture.source);
  if (texture.sampler >= 0) {
    auto [slot, is_new] = source.samplers.try_emplace(texture.sampler, static_cast<int>(model_.samplers.size()));
    if (is_new) model_.samplers.push_back(in.samplers[static_cast<std::size_t>(texture.sampler)]);
    out.sampler = slot->second;
  }
  if (!texture.extensions.empty())
    note_once(fmt::format("{}: texture extensions not written (pace reads none)", source.file.asset.file));
  model_.textures.push_back(std::move(out));
  return source.textures[index] = static_cast<int>(model_.textures.size() - 1);
}

int AssetExport::copy_material(Source& source, int index) {
  if (const auto found = source.materials.find(index); found != source.materials.end()) return found->second;
  tinygltf::Material material = source.file.model.materials[static_cast<std::size_t>(index)];
  const std::string& file = source.file.asset.file;
  bool texture_extensions = false;
  const auto remap = [&](auto& info) {
    if (info.index >= 0) info.index = copy_texture(source, info.index);
    texture_extensions = texture_extensions || !info.extensions.empty();
    info.extensions.clear();  // KHR_texture_transform and the like: the export does not write them
  };
  remap(material.pbrMetallicRoughness.baseColorTexture);
  remap(material.pbrMetallicRoughness.metallicRoughnessTexture);
  remap(material.normalTexture);
  remap(material.occlusionTexture);
  remap(material.emissiveTexture);
  if (texture_extensions)
    note_once(
        fmt::format("{}: extensions of a material's textures (KHR_texture_transform, ...) not written: the "
                    "export drops them, so its textures are read untransformed",
                    file));
  tinygltf::ExtensionMap kept;
  for (auto& [name, value] : material.extensions) {
    if (name == "KHR_materials_emissive_strength") {
      kept[name] = value;
      emissive_strength_ = true;
    } else {
      note_once(fmt::format("{}: material extension {} not written: pace does not read it", file, name));
    }
  }
  material.extensions = std::move(kept);
  model_.materials.push_back(std::move(material));
  return source.materials[index] = static_cast<int>(model_.materials.size() - 1);
}

int AssetExport::mesh(std::size_t object) {
  const NodeOf at = *object_node_[object];
  Source& source = *sources_[at.source];
  const std::optional<std::size_t> mesh_index = source.file.asset.nodes[at.node].mesh;
  if (!mesh_index) return -1;
  const int index = static_cast<int>(*mesh_index);
  if (const auto found = source.meshes.find(index); found != source.meshes.end()) return found->second;
  const tinygltf::Mesh& in = source.file.model.meshes[*mesh_index];
  tinygltf::Mesh out;
  out.name = in.name;
  out.weights = in.weights;
  for (const tinygltf::Primitive& primitive : in.primitives) {
    const int mode = primitive.mode == -1 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (mode < TINYGLTF_MODE_TRIANGLES) {
      note_once(fmt::format("{}: /meshes/{}: points and lines not written: pace draws triangles only",
                            source.file.asset.file, index));
      continue;
    }
    tinygltf::Primitive copy;
    copy.mode = mode;
    for (const auto& [name, accessor] : primitive.attributes)
      copy.attributes[name] = copy_accessor(source, accessor, TINYGLTF_TARGET_ARRAY_BUFFER);
    for (const auto& target : primitive.targets) {
      std::map<std::string, int> moved;
      for (const auto& [name, accessor] : target)
        moved[name] = copy_accessor(source, accessor, TINYGLTF_TARGET_ARRAY_BUFFER);
      copy.targets.push_back(std::move(moved));
    }
    if (primitive.indices >= 0)
      copy.indices = copy_accessor(source, primitive.indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    if (primitive.material >= 0) copy.material = copy_material(source, primitive.material);
    out.primitives.push_back(std::move(copy));
  }
  int result = -1;
  if (!out.primitives.empty()) {
    model_.meshes.push_back(std::move(out));
    result = static_cast<int>(model_.meshes.size() - 1);
  }
  return source.meshes[index] = result;
}

int AssetExport::light(std::size_t object) {
  const NodeOf at = *object_node_[object];
  Source& source = *sources_[at.source];
  const int index = static_cast<int>(*source.file.asset.nodes[at.node].light);
  if (const auto found = source.lights.find(index); found != source.lights.end()) return found->second;
  model_.lights.push_back(source.file.model.lights[static_cast<std::size_t>(index)]);
  return source.lights[index] = static_cast<int>(model_.lights.size() - 1);
}

int AssetExport::copy_skin(Source& source, int index, std::span<const int> node_of_source_node) {
  const tinygltf::Skin& skin = source.file.model.skins[static_cast<std::size_t>(index)];
  tinygltf::Skin out;
  out.name = skin.name;
  for (const int joint : skin.joints) {
    const int node = node_of_source_node[static_cast<std::size_t>(joint)];
    // place_asset refuses a skin whose joint is not in the scene shown.
    if (node < 0) throw std::logic_error(fmt::format("export: joint node {} of skin {} has no node", joint, index));
    out.joints.push_back(node);
  }
  if (skin.skeleton >= 0) out.skeleton = node_of_source_node[static_cast<std::size_t>(skin.skeleton)];
  if (skin.inverseBindMatrices >= 0)
    out.inverseBindMatrices = copy_accessor(source, skin.inverseBindMatrices, no_target);
  model_.skins.push_back(std::move(out));
  return static_cast<int>(model_.skins.size() - 1);
}

void AssetExport::link_skins(std::span<const int> object_nodes) {
  // Per placement: the exported node of each of the file's nodes (-1: not in the scene).
  std::vector<std::vector<int>> node_of(placement_source_.size());
  for (std::size_t p = 0; p < placement_source_.size(); ++p)
    node_of[p].assign(sources_[placement_source_[p]]->file.asset.nodes.size(), -1);
  for (std::size_t i = 0; i < object_node_.size(); ++i)
    if (object_node_[i]) node_of[object_node_[i]->placement][object_node_[i]->node] = object_nodes[i];
  std::map<std::pair<std::size_t, std::size_t>, int> skins;  // (placement, file's skin) → exported
  for (std::size_t i = 0; i < object_node_.size(); ++i) {
    const scene::SceneObject& object = scene_.objects[i];
    if (!object_node_[i] || !object.deformer || !object.deformer->skin) continue;
    const NodeOf at = *object_node_[i];
    Source& source = *sources_[at.source];
    const std::optional<std::size_t> skin = source.file.asset.nodes[at.node].skin;
    if (!skin) continue;
    auto [slot, is_new] = skins.try_emplace({at.placement, *skin}, -1);
    if (is_new) slot->second = copy_skin(source, static_cast<int>(*skin), node_of[at.placement]);
    model_.nodes[static_cast<std::size_t>(object_nodes[i])].skin = slot->second;
  }
}

void AssetExport::declare_extensions() {
  const auto use = [&](const std::string& name, bool required) {
    if (!lists(model_.extensionsUsed, name)) model_.extensionsUsed.push_back(name);
    if (required && !lists(model_.extensionsRequired, name)) model_.extensionsRequired.push_back(name);
  };
  if (quantized_) use("KHR_mesh_quantization", true);
  if (emissive_strength_) use("KHR_materials_emissive_strength", false);
}

}  // namespace pace::exporter
