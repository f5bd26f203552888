#pragma once
// The glTF assets of a scene (a scene that is one, or objects that place one) written back into an
// exported model, as the files have them: each asset node's mesh (every triangle primitive with its
// attributes, indices, morph targets and material, the material's textures, samplers and images),
// its skin (joints as the exported nodes of the joint objects, the file's inverse bind matrices),
// its KHR light. Accessors are read through pace_gltf's checked reader (AccessorBytes), copied into the
// exporter's one buffer and re-indexed; motion is not copied here: the exporter bakes it from the scene's objects, as
// pace plays it. docs/gltf-export.md, "Scenes with glTF assets".

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <tiny_gltf.h>

#include "gltf_buffer.h"
#include "pace/gltf/accessor_bytes.h"
#include "pace/gltf/gltf_model.h"
#include "pace/scene/scene.h"

namespace pace::exporter {

class AssetExport {
 public:
  // Reads again every asset the scene places (or is) and matches its nodes to the scene's objects.
  // Throws gltf::AssetError (InputError) when an asset cannot be read.
  AssetExport(const scene::Scene& scene, tinygltf::Model& model, GltfBuffer& buffer, std::vector<std::string>& notes);
  ~AssetExport();

  // Whether the object is a node of an asset (SceneObject::from_asset).
  bool is_asset_node(std::size_t object) const noexcept { return object_node_[object].has_value(); }

  // The exported mesh of an asset node (-1: none), copied once per asset mesh.
  int mesh(std::size_t object);

  // The exported KHR_lights_punctual light of a node light's object, copied from its asset.
  int light(std::size_t object);

  // After every object has its node (object_nodes[i]): the skins of skinned asset nodes.
  void link_skins(std::span<const int> object_nodes);

  // The extensions the copied parts use, added to the model's lists.
  void declare_extensions();

 private:
  struct Source {
    gltf::EditableAsset file;
    std::optional<gltf::AccessorBytes> bytes;      // of file.model, which the Source holds in place
    std::map<std::pair<int, int>, int> accessors;  // (source accessor, target) → exported
    std::map<int, int> meshes, materials, textures, images, samplers, lights;
  };
  // An asset node placed in the scene: the file's node, in one placement of that file (an asset
  // placed twice shares its meshes, but each placement has its own joints).
  struct NodeOf {
    std::size_t source = 0;
    std::size_t placement = 0;
    std::size_t node = 0;
  };

  void add_source(const std::string& file, const std::string& prefix);
  void note_once(std::string line);
  int copy_accessor(Source& source, int index, int target);
  int copy_material(Source& source, int index);
  int copy_texture(Source& source, int index);
  int copy_image(Source& source, int index);
  int copy_skin(Source& source, int index, std::span<const int> node_of_source_node);

  const scene::Scene& scene_;
  tinygltf::Model& model_;
  GltfBuffer& buffer_;
  std::vector<std::string>& notes_;
  std::vector<std::unique_ptr<Source>> sources_;    // one per file
  std::vector<std::size_t> placement_source_;       // per placement
  std::vector<std::optional<NodeOf>> object_node_;  // per scene object
  bool quantized_ = false;
  bool emissive_strength_ = false;
};

}  // namespace pace::exporter
