#pragma once
// glTF materials as pace materials: base colour factor and texture, emissive factor and texture
// (with KHR_materials_emissive_strength), each texture's KHR_texture_transform, alpha mode and
// cutoff, double-sidedness. Each texture is decoded once (OpenImageIO, through pace_image) and
// shared. Internal to pace_gltf.

#include <memory>
#include <string>
#include <vector>

#include "gltf_document.h"
#include "load_context.h"
#include "pace/world/frame_description.h"

namespace pace::gltf {

class MaterialTable {
 public:
  // Reads every material; throws AssetError at the material, texture or image that is wrong.
  MaterialTable(const Document& document, const LoadContext& context);

  // glTF material `index` (-1: the spec's default material). Throws AssetError at `used_at` if it
  // does not exist.
  const world::Material& material(int index, const std::string& used_at) const;

 private:
  std::shared_ptr<const world::Texture> texture(const Document& document, int index, const std::string& used_at);
  // The textureInfo's KHR_texture_transform (the identity without one); warns when the texture
  // coordinate set it reads is not TEXCOORD_0.
  world::UvTransform uv_transform(const tinygltf::TextureInfo& info, const std::string& used_at) const;

  const LoadContext* context_;
  std::vector<world::Material> materials_;
  std::vector<std::shared_ptr<const world::Texture>> textures_;  // by texture index, decoded on first use
  world::Material default_material_;
};

}  // namespace pace::gltf
