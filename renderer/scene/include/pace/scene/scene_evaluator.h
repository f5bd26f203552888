#pragma once
// A scene at one moment: every channel evaluated, hierarchies flattened into world transforms.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "pace/scene/mesh_deformation.h"
#include "pace/scene/scene.h"
#include "pace/world/frame_description.h"

namespace pace::scene {

// The geometry of a scene, built once: one prototype per distinct shape (and one of its own for
// each object whose mesh deforms), and for each object the prototype it instances.
struct ScenePrototypes {
  static constexpr std::uint32_t no_prototype = 0xFFFFFFFFu;  // an object with nothing to draw

  std::vector<world::Prototype> prototypes;
  std::vector<std::uint32_t> object_prototype;  // per Scene::objects entry, or no_prototype
};

// Loads meshes and tessellates shapes. Throws SceneError naming the object's mesh file when a
// mesh cannot be loaded.
ScenePrototypes build_prototypes(const Scene& scene);

// Whether the object's mesh changes shape from frame to frame (a skin, or keyed morph weights).
bool deforms(const SceneObject& object) noexcept;

// The parameter u that a channel following timing `timing_name` sees at time t (frames).
double timing_parameter(const Scene& scene, const std::string& timing_name, double t) noexcept;

// Where a point motion is at time t (frames).
glm::dvec3 evaluate_point(const Scene& scene, const PointMotion& motion, double t) noexcept;

// Object-to-world transforms of every object at time t (frames), parents applied.
std::vector<glm::dmat4> world_transforms(const Scene& scene, double t);

// One object's world transform at t: only its chain of parents is evaluated.
glm::dmat4 world_transform(const Scene& scene, std::size_t object, double t) noexcept;

// The times (frames) where the object's world motion may kink or jump: the knots of its own and its
// parents' channels that follow the global timing, sorted, without repeats.
std::vector<double> motion_breakpoints(const Scene& scene, std::size_t object);

// Seconds at a frame: frame / fps for an asset (Scene::from_asset), else
// (frame − frame_start) / fps.
double seconds_at(const Scene& scene, double frame) noexcept;

// An object's morph target weights at t (frames), one per target of its mesh, each channel on its
// own timing; empty for an object without a deformer. The one evaluation that rendering,
// `pace speed` and the tests' world-motion dump share.
std::vector<double> morph_weights(const Scene& scene, std::size_t object, double t);

// The vertices of a deforming object's mesh at t, given every object's world transform at t: morph
// weights applied, then the skin (in world space: a skinned mesh is placed by its joints alone).
MeshVertices deformed_vertices(const Scene& scene, std::size_t object, const std::vector<glm::dmat4>& world, double t);

// The camera at time t (frames).
world::CameraPose camera_pose(const Scene& scene, double t) noexcept;

// Everything the renderer needs for `frame`; with shutter > 0, instances also carry their
// transforms at frame + shutter for motion blur. Objects with nothing to draw (or nothing drawable
// this frame) have no instance; `instance_objects`, when given, receives each instance's object.
world::FrameDescription describe_frame(const Scene& scene, const ScenePrototypes& prototypes, double frame,
                                       double shutter, std::vector<std::size_t>* instance_objects = nullptr);

}  // namespace pace::scene
