#pragma once
// A scene at one moment: every channel evaluated, hierarchies flattened into world transforms.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "pace/scene/scene.h"
#include "pace/trace/frame_description.h"

namespace pace::render {

// The geometry of a scene, built once: one prototype per distinct shape, and for each object
// the prototype it instances.
struct ScenePrototypes {
  std::vector<Prototype> prototypes;
  std::vector<std::uint32_t> object_prototype;  // per Scene::objects entry
};

// Loads meshes and tessellates shapes. Throws SceneError naming the object's mesh file when a
// mesh cannot be loaded.
ScenePrototypes build_prototypes(const Scene& scene);

// The parameter u that a channel following timing `timing_name` sees at time t (frames).
double timing_parameter(const Scene& scene, const std::string& timing_name, double t) noexcept;

// Where a point motion is at time t (frames).
glm::dvec3 evaluate_point(const Scene& scene, const PointMotion& motion, double t) noexcept;

// Object-to-world transforms of every object at time t (frames), parents applied.
std::vector<glm::dmat4> world_transforms(const Scene& scene, double t);

// The camera at time t (frames).
CameraPose camera_pose(const Scene& scene, double t) noexcept;

// Everything the renderer needs for `frame`; with shutter > 0, instances also carry their
// transforms at frame + shutter for motion blur.
FrameDescription describe_frame(const Scene& scene, const ScenePrototypes& prototypes, double frame, double shutter);

}  // namespace pace::render
