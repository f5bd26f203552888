#pragma once
// What the ray tracer needs to draw one frame, with every motion already evaluated.
// The scene layer (scene.h) produces it from a scene file and a frame number; the
// renderer (renderer.h) consumes it. Nothing here knows about curves or JSON.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace pace::world {

// A pinhole or orthographic camera, world units. `up` need not be orthogonal to the view.
struct CameraPose {
  enum class Projection { perspective, orthographic };
  Projection projection = Projection::perspective;
  glm::dvec3 position{0, 0, 5};
  glm::dvec3 look_at{0, 0, 0};
  glm::dvec3 up{0, 1, 0};
  double fov_y_degrees = 40;  // perspective: full vertical field of view
  double view_height = 10;    // orthographic: height of the view in world units
  double near_clip = 0;       // nothing nearer than this along the view axis is seen (glTF znear); world units
};

struct Light {
  enum class Type { directional, point, ambient, spot };
  Type type = Type::ambient;
  glm::dvec3 direction{0, -1, 0};  // directional, spot: the way the light travels (need not be unit)
  glm::dvec3 position{0, 0, 0};    // point, spot: where it is; intensity falls off as 1/d^2
  glm::dvec3 color{1, 1, 1};       // linear RGB
  double intensity = 1;
  // point, spot: no light beyond this distance, fading by the window max(0, 1 − (d/range)⁴) before
  // it (KHR_lights_punctual's recommendation); 0 = unlimited. World units.
  double range = 0;
  // spot: full intensity within inner_cone of `direction`, none beyond outer_cone, between them
  // glTF's smooth fall-off; half angles in degrees, 0 <= inner < outer <= 90.
  double inner_cone_degrees = 0;
  double outer_cone_degrees = 45;
};

// Triangle soup in object space. Normals are per vertex (same count as positions) or empty,
// in which case the renderer shades with the geometric normal. A triangle's front face is the one
// its corners go round counter-clockwise (glTF's rule).
struct TriangleMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;  // three per triangle
  std::vector<glm::vec2> texcoords;    // empty or one per vertex; (0, 0) is the image's top-left corner
  std::vector<glm::vec4> colors;       // empty or one per vertex: linear RGBA, multiplies the material's
  // Empty, or one per triangle: its index into Prototype::materials.
  std::vector<std::uint32_t> triangle_materials;
};

// An image that texture coordinates look up: 8-bit RGBA as stored in the file, rows from the top.
struct Texture {
  enum class Wrap { repeat, clamp, mirror };
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // 4 x width x height, row-major
  bool srgb = true;                // RGB is sRGB-encoded colour (alpha is always linear)
  Wrap wrap_s = Wrap::repeat;      // along u (x)
  Wrap wrap_t = Wrap::repeat;      // along v (y)
  bool nearest = false;            // nearest texel rather than bilinear
  std::string name;                // for messages
};

// Where a texture is read (KHR_texture_transform): uv' = offset + R(rotation) (scale ⊙ uv), the
// extension's T · R · S, R taking (1, 0) to (cos, -sin): counter-clockwise as the image is seen (v
// points down), so the image turns clockwise. The identity by default.
struct UvTransform {
  glm::vec2 offset{0.0f};
  float rotation = 0.0f;  // radians
  glm::vec2 scale{1.0f};
  bool operator==(const UvTransform&) const = default;
};

// How a triangle is shaded (glTF's metallic-roughness material, seen by a Lambert renderer: its
// base colour and emission; metal and roughness do not change a preview).
struct Material {
  enum class AlphaMode { opaque, mask, blend };
  glm::vec4 base_color{1.0f};                         // linear RGBA factor
  std::shared_ptr<const Texture> base_color_texture;  // may be null; multiplies base_color
  UvTransform base_color_uv;                          // where base_color_texture is read
  glm::vec3 emissive{0.0f};                           // linear RGB radiance added to the shading
  std::shared_ptr<const Texture> emissive_texture;    // may be null; multiplies emissive
  UvTransform emissive_uv;                            // where emissive_texture is read
  AlphaMode alpha_mode = AlphaMode::opaque;
  float alpha_cutoff = 0.5f;  // mask: surfaces whose alpha is below it are not there
  bool double_sided = true;   // false: back faces are not there (rays pass through them)
  std::string name;
};

// Geometry built once per render and shared by every instance of it: one BVH each.
struct Prototype {
  enum class Kind { sphere, mesh };
  Kind kind = Kind::mesh;
  double sphere_radius = 1;  // sphere: centred at the object-space origin
  TriangleMesh mesh;         // mesh
  // Empty: every triangle has the instance's colour. Otherwise what triangle_materials index
  // (material 0 when triangle_materials is empty); the instance colour multiplies it.
  std::vector<Material> materials;
  // A mesh whose vertices each frame replaces (FrameDescription::deformed, for skins and morph
  // targets): its BVH is refitted per frame instead of built once.
  bool deforming = false;
  std::string name;  // for messages and statistics
};

// One placed copy of a prototype. Transforms map object space to world space (affine).
// transform_close is the transform at the end of the shutter interval; equal to
// transform_open when there is no motion blur or the object does not move.
struct Instance {
  std::uint32_t prototype = 0;
  glm::dmat4 transform_open{1.0};
  glm::dmat4 transform_close{1.0};
  glm::dvec3 color{0.8, 0.8, 0.8};  // linear RGB albedo
  // Placed the same at every time of the scene (the scene layer says so, from its channels): the
  // renderer may then trace its geometry baked into world space, in a scene of still objects.
  bool still = false;
};

// A deforming prototype's vertices for one frame, in its object space.
struct DeformedMesh {
  std::uint32_t prototype = 0;
  std::vector<glm::vec3> positions;  // one per vertex of the prototype's mesh
  std::vector<glm::vec3> normals;    // as many as the prototype's mesh has (none or one per vertex)
};

// Whether the renderer can place an instance with this transform: every entry finite and within
// max_transform_entry (Embree takes single precision), and its linear part not collapsed — the
// absolute determinant above min_transform_determinant, below which normals are undefined. The
// renderer rejects other instances; the scene layer leaves such an object out of that frame (a
// scale channel passing through 0 hides it).
inline constexpr double max_transform_entry = 1e30;
inline constexpr double min_transform_determinant = 1e-30;
[[nodiscard]] bool is_renderable_transform(const glm::dmat4& transform) noexcept;

struct FrameDescription {
  CameraPose camera;
  std::vector<Light> lights;
  std::vector<Instance> instances;
  glm::dvec3 background{0, 0, 0};
  // New vertices for deforming prototypes only (at most one entry each); a deforming prototype
  // without an entry keeps the vertices it had.
  std::vector<DeformedMesh> deformed;
  // Empty: shaded as above. Otherwise one linear RGB colour per instance, each drawn in its colour
  // unlit (no lights, materials, textures or emission): `pace render --shading speed`.
  std::vector<glm::vec3> flat_colors;
};

}  // namespace pace::world
