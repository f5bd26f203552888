#pragma once
// A prototype's materials prepared for tracing (glTF's metallic-roughness material as a Lambert
// preview sees it): base colour factor × base colour texture × vertex colour, emission factor ×
// emissive texture (each read where its UV transform says), alpha MASK with its cutoff, single-sided
// faces. Textures are decoded once to
// linear float RGBA (sRGB by the IEC 61966-2-1 formula) and sampled bilinearly (or nearest) with
// their wrap modes. Only prototypes that need it get one: a mesh whose materials are all one
// untextured, opaque, double-sided, non-emitting colour without vertex colours is shaded like any
// other mesh, by a constant albedo.

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "pace/world/frame_description.h"

namespace pace::trace {

// A texture as shading reads it: linear RGBA floats, rows from the top.
struct LinearTexture {
  int width = 0;
  int height = 0;
  std::vector<glm::vec4> texels;  // width x height, row-major
  world::Texture::Wrap wrap_s = world::Texture::Wrap::repeat;
  world::Texture::Wrap wrap_t = world::Texture::Wrap::repeat;
  bool nearest = false;
};

// `texture` decoded: RGB through the sRGB transfer function when texture.srgb, alpha / 255.
[[nodiscard]] LinearTexture linear_texture(const world::Texture& texture);

// The texture at texture coordinates `uv` ((0, 0) the image's top-left corner, (1, 1) its
// bottom-right), bilinear between texel centres unless nearest, wrapped per axis. Non-finite
// coordinates read texel (0, 0).
[[nodiscard]] glm::vec4 sample_texture(const LinearTexture& texture, glm::vec2 uv) noexcept;

// `transform` as the matrix that takes (u, v, 1) to the coordinates a texture is read at.
[[nodiscard]] glm::mat3x2 uv_matrix(const world::UvTransform& transform) noexcept;

struct PreparedMaterial {
  glm::vec4 base_color{1.0f};
  const LinearTexture* base_color_texture = nullptr;  // owned by PrototypeMaterials
  glm::mat3x2 base_color_uv{1.0f};                    // uv_matrix(Material::base_color_uv)
  glm::vec3 emissive{0.0f};
  const LinearTexture* emissive_texture = nullptr;
  glm::mat3x2 emissive_uv{1.0f};
  bool mask = false;  // alphaMode MASK: a hit whose alpha is below alpha_cutoff is not there
  float alpha_cutoff = 0.5f;
  bool double_sided = true;
};

// What a hit's material gives shading.
struct MaterialSample {
  glm::vec3 albedo;    // linear RGB, before the instance colour
  glm::vec3 emissive;  // linear RGB radiance
};

class PrototypeMaterials {
 public:
  // The materials of a validated mesh prototype, or nothing when a constant albedo shades it the
  // same (see above; constant_albedo() then gives that albedo).
  [[nodiscard]] static std::unique_ptr<PrototypeMaterials> prepare(const world::Prototype& prototype);

  // The constant albedo factor of a prototype prepare() returned nothing for: its one material's
  // base colour, white without materials.
  [[nodiscard]] static glm::vec3 constant_albedo(const world::Prototype& prototype) noexcept;

  // The material's colour and emission at barycentric (u, v) of triangle `triangle`.
  [[nodiscard]] MaterialSample sample(std::uint32_t triangle, float u, float v) const noexcept;

  // Whether a camera ray coming along `direction` (object space) sees triangle `triangle` at
  // (u, v): not on the back of a single-sided face, nor where a MASK material's alpha is below its
  // cutoff.
  [[nodiscard]] bool is_seen(std::uint32_t triangle, float u, float v, glm::vec3 direction) const noexcept;

  // Whether triangle `triangle` blocks light at (u, v): everywhere but where a MASK material's
  // alpha is below its cutoff. Both sides of a single-sided face cast shadows, as in Blender.
  [[nodiscard]] bool is_opaque(std::uint32_t triangle, float u, float v) const noexcept;

  // Whether is_seen() or is_opaque() can return false: Embree filters are needed.
  [[nodiscard]] bool filters_camera_rays() const noexcept { return filters_camera_rays_; }
  [[nodiscard]] bool filters_shadow_rays() const noexcept { return filters_shadow_rays_; }
  [[nodiscard]] bool emits() const noexcept { return emits_; }

 private:
  explicit PrototypeMaterials(const world::Prototype& prototype);
  [[nodiscard]] const PreparedMaterial& material_of(std::uint32_t triangle) const noexcept;
  [[nodiscard]] glm::vec2 texcoord(std::uint32_t triangle, float u, float v) const noexcept;
  // Whether a hit at (u, v) is there for `material`'s alpha mode: always, but for MASK where the
  // alpha (factor x texture x vertex colour) is below the cutoff.
  [[nodiscard]] bool passes_mask(const PreparedMaterial& material, std::uint32_t triangle, float u,
                                 float v) const noexcept;

  const world::TriangleMesh* mesh_;  // the prototype's (its vertices may change each frame; the topology does not)
  std::vector<PreparedMaterial> materials_;
  std::vector<std::unique_ptr<LinearTexture>> textures_;
  bool filters_camera_rays_ = false;
  bool filters_shadow_rays_ = false;
  bool emits_ = false;
};

}  // namespace pace::trace
