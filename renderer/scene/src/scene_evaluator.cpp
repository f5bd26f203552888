#include "pace/scene/scene_evaluator.h"

#include <cmath>
#include <map>
#include <string>

#include <fmt/core.h>
#include <glm/gtc/matrix_transform.hpp>

#include "pace/scene/mesh_loader.h"
#include "pace/scene/scene_error.h"
#include "pace/trace/shapes.h"

namespace pace::render {
namespace {

// Objects with equal keys share one prototype (one BVH).
std::string prototype_key(const ShapeSpec& shape) {
  switch (shape.kind) {
    case ShapeSpec::Kind::sphere: return fmt::format("sphere {}", shape.radius);
    case ShapeSpec::Kind::box: return fmt::format("box {} {} {}", shape.box_size.x, shape.box_size.y, shape.box_size.z);
    case ShapeSpec::Kind::plane: return fmt::format("plane {} {}", shape.plane_size.x, shape.plane_size.y);
    case ShapeSpec::Kind::cylinder: return fmt::format("cylinder {} {}", shape.radius, shape.height);
    case ShapeSpec::Kind::mesh: return "mesh " + shape.mesh_file;
  }
  return {};
}

Prototype make_prototype(const Scene& scene, std::size_t object_index) {
  const SceneObject& object = scene.objects[object_index];
  const ShapeSpec& shape = object.shape;
  switch (shape.kind) {
    case ShapeSpec::Kind::sphere: return make_sphere(shape.radius);
    case ShapeSpec::Kind::box: return make_box(shape.box_size);
    case ShapeSpec::Kind::plane: return make_plane(shape.plane_size);
    case ShapeSpec::Kind::cylinder: return make_cylinder(shape.radius, shape.height);
    case ShapeSpec::Kind::mesh: try { return load_obj_mesh(shape.mesh_file);
      } catch (const std::exception& e) {
        throw SceneError(scene.file, fmt::format("/objects/{}/file", object_index), {},
                         fmt::format("cannot load mesh: {}", e.what()));
      }
  }
  return {};
}

// The object's own transform at t: its pivot placed at its position, rotated and scaled about it.
glm::dmat4 local_transform(const Scene& scene, const SceneObject& object, double t) noexcept {
  const glm::dvec3 position = evaluate_point(scene, object.position, t);
  const glm::dvec3 scale = object.scale.evaluate(timing_parameter(scene, object.scale.timing, t));
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), position);
  if (object.rotation) {
    const auto& rotation = *object.rotation;
    m = m * glm::dmat4(anim::evaluate(rotation, timing_parameter(scene, anim::timing_of(rotation), t)));
  }
  m = glm::scale(m, scale);
  return glm::translate(m, -object.pivot);
}

}  // namespace

ScenePrototypes build_prototypes(const Scene& scene) {
  ScenePrototypes result;
  std::map<std::string, std::uint32_t> index_by_key;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const std::string key = prototype_key(scene.objects[i].shape);
    auto found = index_by_key.find(key);
    if (found == index_by_key.end()) {
      result.prototypes.push_back(make_prototype(scene, i));
      result.prototypes.back().name = key;
      found = index_by_key.emplace(key, static_cast<std::uint32_t>(result.prototypes.size() - 1)).first;
    }
    result.object_prototype.push_back(found->second);
  }
  return result;
}

double timing_parameter(const Scene& scene, const std::string& timing_name, double t) noexcept {
  // Names were checked against the registry when the scene was read.
  if (timing_name.empty() || !scene.timings.contains(timing_name)) return scene.timings.global().parameter_at(t);
  return scene.timings.find(timing_name).parameter_at(t);
}

glm::dvec3 evaluate_point(const Scene& scene, const PointMotion& motion, double t) noexcept {
  struct Visitor {
    const Scene& scene;
    double t;
    glm::dvec3 operator()(const glm::dvec3& fixed) const noexcept { return fixed; }
    glm::dvec3 operator()(const anim::Vec3Channel& keyed) const noexcept {
      return keyed.evaluate(timing_parameter(scene, keyed.timing, t));
    }
    glm::dvec3 operator()(const anim::PositionMotion& path) const noexcept { return path.position(t); }
  };
  return std::visit(Visitor{scene, t}, motion);
}

std::vector<glm::dmat4> world_transforms(const Scene& scene, double t) {
  std::vector<glm::dmat4> world(scene.objects.size(), glm::dmat4(1.0));
  for (const std::size_t i : scene.evaluation_order) {
    const SceneObject& object = scene.objects[i];
    const glm::dmat4 local = local_transform(scene, object, t);
    world[i] = object.parent ? world[*object.parent] * local : local;
  }
  return world;
}

CameraPose camera_pose(const Scene& scene, double t) noexcept {
  CameraPose pose;
  pose.projection = scene.camera.projection;
  pose.position = evaluate_point(scene, scene.camera.position, t);
  pose.look_at = evaluate_point(scene, scene.camera.look_at, t);
  pose.up = scene.camera.up;
  pose.fov_y_degrees = scene.camera.fov_y_degrees;
  pose.view_height = scene.camera.view_height;
  return pose;
}

FrameDescription describe_frame(const Scene& scene, const ScenePrototypes& prototypes, double frame, double shutter) {
  FrameDescription description;
  description.camera = camera_pose(scene, frame);
  description.lights = scene.lights;
  description.background = scene.background;
  const std::vector<glm::dmat4> open = world_transforms(scene, frame);
  const std::vector<glm::dmat4> shutter_close =
      shutter > 0 ? world_transforms(scene, frame + shutter) : std::vector<glm::dmat4>();
  const std::vector<glm::dmat4>& close = shutter > 0 ? shutter_close : open;  // no copy without blur
  description.instances.reserve(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    // What the renderer cannot place is left out of this frame (a scale passing through 0).
    if (!is_renderable_transform(open[i]) || !is_renderable_transform(close[i])) continue;
    Instance instance;
    instance.prototype = prototypes.object_prototype[i];
    instance.transform_open = open[i];
    instance.transform_close = close[i];
    instance.color = object.color.evaluate(timing_parameter(scene, object.color.timing, frame));
    description.instances.push_back(instance);
  }
  return description;
}

}  // namespace pace::render
