#include "material_shading.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "pace/image/srgb.h"
#include "vertex_interpolation.h"

namespace pace::trace {
namespace {

// Texel index `i` (may be outside 0..size-1 by one) wrapped into 0..size-1.
int wrap_index(int i, int size, world::Texture::Wrap wrap) noexcept {
  switch (wrap) {
    case world::Texture::Wrap::clamp: return std::clamp(i, 0, size - 1);
    case world::Texture::Wrap::mirror: {
      const int period = 2 * size;
      const int m = ((i % period) + period) % period;
      return m < size ? m : period - 1 - m;
    }
    case world::Texture::Wrap::repeat: break;
  }
  return ((i % size) + size) % size;
}

// A texture coordinate brought into one period of its wrap mode, so texel indices stay small.
float reduce(float t, world::Texture::Wrap wrap) noexcept {
  switch (wrap) {
    case world::Texture::Wrap::clamp: return std::clamp(t, 0.0f, 1.0f);
    case world::Texture::Wrap::mirror: return t - 2.0f * std::floor(0.5f * t);  // [0, 2)
    case world::Texture::Wrap::repeat: break;
  }
  return t - std::floor(t);  // [0, 1)
}

glm::vec4 texel(const LinearTexture& texture, int x, int y) noexcept {
  return texture.texels[static_cast<std::size_t>(wrap_index(y, texture.height, texture.wrap_t)) *
                            static_cast<std::size_t>(texture.width) +
                        static_cast<std::size_t>(wrap_index(x, texture.width, texture.wrap_s))];
}

bool is_constant(const world::Prototype& prototype) noexcept {
  if (prototype.materials.empty()) return true;
  if (!prototype.mesh.colors.empty()) return false;
  const world::Material& first = prototype.materials.front();
  return std::all_of(prototype.materials.begin(), prototype.materials.end(), [&](const world::Material& m) {
    return m.base_color == first.base_color && m.base_color_texture == nullptr && m.emissive == glm::vec3(0.0f) &&
           m.alpha_mode != world::Material::AlphaMode::mask && m.double_sided;
  });
}

}  // namespace

LinearTexture linear_texture(const world::Texture& texture) {
  std::array<float, 256> rgb{}, alpha{};
  for (int code = 0; code < 256; ++code) {
    const float encoded = static_cast<float>(code) / 255.0f;
    rgb[static_cast<std::size_t>(code)] = texture.srgb ? image::decode_srgb(encoded) : encoded;
    alpha[static_cast<std::size_t>(code)] = encoded;
  }
  LinearTexture linear;
  linear.width = texture.width;
  linear.height = texture.height;
  linear.wrap_s = texture.wrap_s;
  linear.wrap_t = texture.wrap_t;
  linear.nearest = texture.nearest;
  linear.texels.resize(static_cast<std::size_t>(texture.width) * static_cast<std::size_t>(texture.height));
  for (std::size_t i = 0; i < linear.texels.size(); ++i) {
    const std::uint8_t* p = &texture.rgba[4 * i];
    linear.texels[i] = {rgb[p[0]], rgb[p[1]], rgb[p[2]], alpha[p[3]]};
  }
  return linear;
}

glm::vec4 sample_texture(const LinearTexture& texture, glm::vec2 uv) noexcept {
  if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return texture.texels.front();
  // Continuous texel coordinates: texel (i, j) has its centre at (i + 0.5, j + 0.5).
  const float x = reduce(uv.x, texture.wrap_s) * static_cast<float>(texture.width);
  const float y = reduce(uv.y, texture.wrap_t) * static_cast<float>(texture.height);
  if (texture.nearest) return texel(texture, static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y)));
  const float fx = x - 0.5f, fy = y - 0.5f;
  const float x0 = std::floor(fx), y0 = std::floor(fy);
  const float wx = fx - x0, wy = fy - y0;
  const int i = static_cast<int>(x0), j = static_cast<int>(y0);
  const glm::vec4 top = (1.0f - wx) * texel(texture, i, j) + wx * texel(texture, i + 1, j);
  const glm::vec4 bottom = (1.0f - wx) * texel(texture, i, j + 1) + wx * texel(texture, i + 1, j + 1);
  return (1.0f - wy) * top + wy * bottom;
}

glm::mat3x2 uv_matrix(const world::UvTransform& transform) noexcept {
  // Columns: where (1, 0) and (0, 1) go, R · S, and the offset T (KHR_texture_transform's T · R · S).
  // R has rows (cos, sin) and (-sin, cos): the spec's example (offset [0, 1], rotation pi/2, scale
  // [0.5, 0.5] shows "the lower left quadrant") and three.js read it so; its GLSL mat3, taken as
  // columns, would turn the other way.
  const double c = std::cos(static_cast<double>(transform.rotation));
  const double s = std::sin(static_cast<double>(transform.rotation));
  const glm::vec2 u_axis = glm::vec2(glm::dvec2(c, -s) * static_cast<double>(transform.scale.x));
  const glm::vec2 v_axis = glm::vec2(glm::dvec2(s, c) * static_cast<double>(transform.scale.y));
  return glm::mat3x2(u_axis, v_axis, transform.offset);
}

std::unique_ptr<PrototypeMaterials> PrototypeMaterials::prepare(const world::Prototype& prototype) {
  if (prototype.kind != world::Prototype::Kind::mesh || is_constant(prototype)) return nullptr;
  return std::unique_ptr<PrototypeMaterials>(new PrototypeMaterials(prototype));
}

glm::vec3 PrototypeMaterials::constant_albedo(const world::Prototype& prototype) noexcept {
  return prototype.materials.empty() ? glm::vec3(1.0f) : glm::vec3(prototype.materials.front().base_color);
}

PrototypeMaterials::PrototypeMaterials(const world::Prototype& prototype) : mesh_(&prototype.mesh) {
  const auto prepared_texture = [&](const std::shared_ptr<const world::Texture>& texture) -> const LinearTexture* {
    if (texture == nullptr) return nullptr;
    textures_.push_back(std::make_unique<LinearTexture>(linear_texture(*texture)));
    return textures_.back().get();
  };
  for (const world::Material& source : prototype.materials) {
    PreparedMaterial material;
    material.base_color = source.base_color;
    // Texture coordinates are needed to sample; without them glTF reads texel (0, 0) everywhere.
    material.base_color_texture = prepared_texture(source.base_color_texture);
    material.base_color_uv = uv_matrix(source.base_color_uv);
    material.emissive = source.emissive;
    material.emissive_texture = prepared_texture(source.emissive_texture);
    material.emissive_uv = uv_matrix(source.emissive_uv);
    material.mask = source.alpha_mode == world::Material::AlphaMode::mask;
    material.alpha_cutoff = source.alpha_cutoff;
    material.double_sided = source.double_sided;
    filters_camera_rays_ = filters_camera_rays_ || material.mask || !material.double_sided;
    filters_shadow_rays_ = filters_shadow_rays_ || material.mask;
    emits_ = emits_ || material.emissive != glm::vec3(0.0f);
    materials_.push_back(material);
  }
  if (materials_.empty()) materials_.emplace_back();  // vertex colours alone
}

const PreparedMaterial& PrototypeMaterials::material_of(std::uint32_t triangle) const noexcept {
  return mesh_->triangle_materials.empty() ? materials_.front() : materials_[mesh_->triangle_materials[triangle]];
}

glm::vec2 PrototypeMaterials::texcoord(std::uint32_t triangle, float u, float v) const noexcept {
  if (mesh_->texcoords.empty()) return glm::vec2(0.0f);
  return at_barycentric(mesh_->texcoords, mesh_->indices, triangle, u, v);
}

bool PrototypeMaterials::passes_mask(const PreparedMaterial& material, std::uint32_t triangle, float u,
                                     float v) const noexcept {
  if (!material.mask) return true;
  float alpha = material.base_color.a;
  if (material.base_color_texture != nullptr)
    alpha *=
        sample_texture(*material.base_color_texture, material.base_color_uv * glm::vec3(texcoord(triangle, u, v), 1.0f))
            .a;
  if (!mesh_->colors.empty()) alpha *= at_barycentric(mesh_->colors, mesh_->indices, triangle, u, v).a;
  return alpha >= material.alpha_cutoff;
}

MaterialSample PrototypeMaterials::sample(std::uint32_t triangle, float u, float v) const noexcept {
  const PreparedMaterial& material = material_of(triangle);
  glm::vec3 albedo(material.base_color);
  glm::vec3 emissive = material.emissive;
  if (material.base_color_texture != nullptr || material.emissive_texture != nullptr) {
    const glm::vec3 uv1(texcoord(triangle, u, v), 1.0f);
    if (material.base_color_texture != nullptr)
      albedo *= glm::vec3(sample_texture(*material.base_color_texture, material.base_color_uv * uv1));
    if (material.emissive_texture != nullptr)
      emissive *= glm::vec3(sample_texture(*material.emissive_texture, material.emissive_uv * uv1));
  }
  if (!mesh_->colors.empty()) albedo *= glm::vec3(at_barycentric(mesh_->colors, mesh_->indices, triangle, u, v));
  return {albedo, emissive};
}

bool PrototypeMaterials::is_seen(std::uint32_t triangle, float u, float v, glm::vec3 direction) const noexcept {
  const PreparedMaterial& material = material_of(triangle);
  if (!material.double_sided) {
    // The front face is the one its corners go round counter-clockwise (glTF): the ray meets the
    // back when it travels along the face normal. The prototype's own vertices, so deformed
    // meshes and mirrored instances (object space) are judged right.
    const std::uint32_t* corners = &mesh_->indices[3 * static_cast<std::size_t>(triangle)];
    const glm::vec3 a = mesh_->positions[corners[0]];
    const glm::vec3 face = glm::cross(mesh_->positions[corners[1]] - a, mesh_->positions[corners[2]] - a);
    if (glm::dot(face, direction) > 0.0f) return false;
  }
  return passes_mask(material, triangle, u, v);
}

bool PrototypeMaterials::is_opaque(std::uint32_t triangle, float u, float v) const noexcept {
  return passes_mask(material_of(triangle), triangle, u, v);
}

}  // namespace pace::trace
