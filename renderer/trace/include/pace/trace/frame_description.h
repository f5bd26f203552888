#pragma once
// What the ray tracer needs to draw one frame, with every motion already evaluated.
// The scene layer (scene.h) produces it from a scene file and a frame number; the
// renderer (renderer.h) consumes it. Nothing here knows about curves or JSON.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace pace::render {

// A pinhole or orthographic camera, world units. `up` need not be orthogonal to the view.
struct CameraPose {
  enum class Projection { perspective, orthographic };
  Projection projection = Projection::perspective;
  glm::dvec3 position{0, 0, 5};
  glm::dvec3 look_at{0, 0, 0};
  glm::dvec3 up{0, 1, 0};
  double fov_y_degrees = 40;  // perspective: full vertical field of view
  double view_height = 10;    // orthographic: height of the view in world units
};

struct Light {
  enum class Type { directional, point, ambient };
  Type type = Type::ambient;
  glm::dvec3 direction{0, -1, 0};  // directional: the way the light travels (need not be unit)
  glm::dvec3 position{0, 0, 0};    // point: where it is; intensity falls off as 1/d^2
  glm::dvec3 color{1, 1, 1};       // linear RGB
  double intensity = 1;
};

// Triangle soup in object space. Normals are per vertex (same count as positions) or empty,
// in which case the renderer shades with the geometric normal.
struct TriangleMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;  // three per triangle
};

// Geometry built once per render and shared by every instance of it: one BVH each.
struct Prototype {
  enum class Kind { sphere, mesh };
  Kind kind = Kind::mesh;
  double sphere_radius = 1;  // sphere: centred at the object-space origin
  TriangleMesh mesh;         // mesh
  std::string name;          // for messages and statistics
};

// One placed copy of a prototype. Transforms map object space to world space (affine).
// transform_close is the transform at the end of the shutter interval; equal to
// transform_open when there is no motion blur or the object does not move.
struct Instance {
  std::uint32_t prototype = 0;
  glm::dmat4 transform_open{1.0};
  glm::dmat4 transform_close{1.0};
  glm::dvec3 color{0.8, 0.8, 0.8};  // linear RGB albedo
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
};

}  // namespace pace::render
