#include "material_table.h"

#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

#include "json_checks.h"
#include "texture_decode.h"

namespace pace::gltf {
namespace {

world::Texture::Wrap wrap_of(int mode) noexcept {
  switch (mode) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return world::Texture::Wrap::clamp;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return world::Texture::Wrap::mirror;
    default: return world::Texture::Wrap::repeat;
  }
}

// `count` finite numbers ≥ 0 (a colour factor), or `fallback` when the file gives none.
std::vector<double> factor(const std::vector<double>& given, std::size_t count, std::vector<double> fallback,
                           const std::string& where, const LoadContext& context) {
  if (given.empty()) return fallback;
  if (given.size() != count) context.fail(where, fmt::format("expected {} numbers, got {}", count, given.size()));
  for (const double x : given) {
    if (!std::isfinite(x) || x < 0) context.fail(where, fmt::format("expected numbers ≥ 0, got {}", x));
  }
  return given;
}

// The numbers of `value[key]` (an array check_schema_types saw hold numbers), `count` of them.
std::vector<double> numbers_of(const tinygltf::Value& value, const char* key, std::size_t count,
                               const std::string& where, const LoadContext& context) {
  const tinygltf::Value& array = value.Get(key);
  if (array.ArrayLen() != count) {
    context.fail(where + "/" + key, fmt::format("expected {} numbers, got {}", count, array.ArrayLen()));
  }
  std::vector<double> result;
  for (std::size_t i = 0; i < count; ++i) result.push_back(array.Get(static_cast<int>(i)).GetNumberAsDouble());
  return result;
}

}  // namespace

MaterialTable::MaterialTable(const Document& document, const LoadContext& context)
    : context_(&context), textures_(document.model.textures.size()) {
  // The spec's default material: white, opaque, single-sided.
  default_material_.double_sided = false;
  default_material_.name = "default";
  for (std::size_t i = 0; i < document.model.materials.size(); ++i) {
    const tinygltf::Material& source = document.model.materials[i];
    const std::string where = pointer("materials", i);
    world::Material material;
    material.name = source.name.empty() ? fmt::format("material {}", i) : source.name;
    const std::vector<double> base = factor(source.pbrMetallicRoughness.baseColorFactor, 4, {1, 1, 1, 1},
                                            where + "/pbrMetallicRoughness/baseColorFactor", context);
    material.base_color = glm::vec4(base[0], base[1], base[2], base[3]);
    const std::string base_at = where + "/pbrMetallicRoughness/baseColorTexture";
    material.base_color_texture = texture(document, source.pbrMetallicRoughness.baseColorTexture.index, base_at);
    if (material.base_color_texture)
      material.base_color_uv = uv_transform(source.pbrMetallicRoughness.baseColorTexture, base_at);
    double strength = 1;
    if (const auto found = source.extensions.find("KHR_materials_emissive_strength");
        found != source.extensions.end()) {
      const tinygltf::Value& value = found->second.Get("emissiveStrength");
      if (value.IsNumber()) strength = value.GetNumberAsDouble();
      if (!(strength >= 0) || !std::isfinite(strength)) {
        context.fail(where + "/extensions/KHR_materials_emissive_strength/emissiveStrength", "expected a number ≥ 0");
      }
    }
    const std::vector<double> emissive =
        factor(source.emissiveFactor, 3, {0, 0, 0}, where + "/emissiveFactor", context);
    material.emissive = glm::vec3(glm::dvec3(emissive[0], emissive[1], emissive[2]) * strength);
    material.emissive_texture = texture(document, source.emissiveTexture.index, where + "/emissiveTexture");
    if (material.emissive_texture)
      material.emissive_uv = uv_transform(source.emissiveTexture, where + "/emissiveTexture");
    if (source.alphaMode == "MASK") {
      material.alpha_mode = world::Material::AlphaMode::mask;
    } else if (source.alphaMode == "BLEND") {
      material.alpha_mode = world::Material::AlphaMode::blend;
      context.warn("alphaMode BLEND is drawn opaque (pace draws no transparency)");
    } else if (source.alphaMode != "OPAQUE") {
      context.fail(where + "/alphaMode",
                   fmt::format("unknown value \"{}\" (expected OPAQUE, MASK or BLEND)", source.alphaMode));
    }
    if (!std::isfinite(source.alphaCutoff) || source.alphaCutoff < 0) {
      context.fail(where + "/alphaCutoff", fmt::format("expected a number ≥ 0, got {}", source.alphaCutoff));
    }
    material.alpha_cutoff = static_cast<float>(source.alphaCutoff);
    material.double_sided = source.doubleSided;
    materials_.push_back(std::move(material));
  }
}

const world::Material& MaterialTable::material(int index, const std::string& used_at) const {
  if (index == -1) return default_material_;
  if (index < 0 || static_cast<std::size_t>(index) >= materials_.size()) {
    context_->fail(used_at, fmt::format("material {} does not exist (there are {})", index, materials_.size()));
  }
  return materials_[static_cast<std::size_t>(index)];
}

world::UvTransform MaterialTable::uv_transform(const tinygltf::TextureInfo& info, const std::string& used_at) const {
  world::UvTransform transform;
  int texcoord = info.texCoord;
  std::string texcoord_at = used_at + "/texCoord";
  if (const auto found = info.extensions.find(texture_transform_extension); found != info.extensions.end()) {
    // check_schema_types saw the types; the counts are checked here.
    const tinygltf::Value& value = found->second;
    const std::string where = used_at + "/extensions/" + texture_transform_extension;
    if (value.Has("offset")) {
      const std::vector<double> offset = numbers_of(value, "offset", 2, where, *context_);
      transform.offset = glm::vec2(glm::dvec2(offset[0], offset[1]));
    }
    if (value.Has("rotation")) transform.rotation = static_cast<float>(value.Get("rotation").GetNumberAsDouble());
    if (value.Has("scale")) {
      const std::vector<double> scale = numbers_of(value, "scale", 2, where, *context_);
      transform.scale = glm::vec2(glm::dvec2(scale[0], scale[1]));
    }
    if (value.Has("texCoord")) {
      texcoord = value.Get("texCoord").GetNumberAsInt();  // the extension's set replaces the textureInfo's
      texcoord_at = where + "/texCoord";
    }
  }
  if (texcoord != 0) {
    context_->warn(
        fmt::format("{}: TEXCOORD_{} is not read (pace reads TEXCOORD_0 only); the texture is read at "
                    "TEXCOORD_0",
                    texcoord_at, texcoord));
  }
  return transform;
}

std::shared_ptr<const world::Texture> MaterialTable::texture(const Document& document, int index,
                                                             const std::string& used_at) {
  if (index == -1) return nullptr;
  const tinygltf::Model& model = document.model;
  if (index < 0 || static_cast<std::size_t>(index) >= model.textures.size()) {
    context_->fail(used_at + "/index",
                   fmt::format("texture {} does not exist (there are {})", index, model.textures.size()));
  }
  auto& cached = textures_[static_cast<std::size_t>(index)];
  if (cached) return cached;
  const tinygltf::Texture& source = model.textures[static_cast<std::size_t>(index)];
  const std::string where = pointer("textures", static_cast<std::size_t>(index));
  if (source.source == -1) {
    context_->warn(
        fmt::format("{} has no image pace can read (an extension's image format?); drawn untextured", where));
    return nullptr;
  }
  if (source.source < 0 || static_cast<std::size_t>(source.source) >= model.images.size()) {
    context_->fail(where + "/source",
                   fmt::format("image {} does not exist (there are {})", source.source, model.images.size()));
  }
  const std::string image_at = pointer("images", static_cast<std::size_t>(source.source));
  const auto encoded = document.encoded_images.find(source.source);
  if (encoded == document.encoded_images.end()) context_->fail(image_at, "the image's bytes were not found");
  const tinygltf::Image& image = model.images[static_cast<std::size_t>(source.source)];
  auto texture = std::make_shared<world::Texture>();
  DecodedImage decoded = decode_texture(encoded->second, image_at, *context_);
  texture->width = decoded.width;
  texture->height = decoded.height;
  texture->rgba = std::move(decoded.rgba);
  texture->name = image.name.empty() ? image.uri : image.name;
  if (source.sampler >= 0) {
    if (static_cast<std::size_t>(source.sampler) >= model.samplers.size()) {
      context_->fail(where + "/sampler",
                     fmt::format("sampler {} does not exist (there are {})", source.sampler, model.samplers.size()));
    }
    const tinygltf::Sampler& sampler = model.samplers[static_cast<std::size_t>(source.sampler)];
    texture->wrap_s = wrap_of(sampler.wrapS);
    texture->wrap_t = wrap_of(sampler.wrapT);
    texture->nearest = sampler.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST;
  } else if (source.sampler < -1) {
    context_->fail(where + "/sampler", fmt::format("sampler {} does not exist", source.sampler));
  }
  cached = texture;
  return cached;
}

}  // namespace pace::gltf
