#include "pace/scene/scene_evaluator.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <glm/gtc/matrix_transform.hpp>

#include "pace/scene/mesh_loader.h"
#include "pace/scene/scene_error.h"
#include "pace/world/shapes.h"

namespace pace::scene {
namespace {

// Objects evaluated per parallel task: one object's transform takes a few hundred ns, so a task
// of 64 is tens of microseconds, and scenes of fewer objects are evaluated on the calling thread.
constexpr std::size_t objects_per_task = 64;

// Fixed morph weights (no skin, nothing keyed) are baked into the object's prototype.
std::vector<double> fixed_weights(const SceneObject& object) {
  std::vector<double> weights;
  if (!object.deformer) return weights;
  for (const anim::ScalarChannel& w : object.deformer->weights) weights.push_back(w.evaluate(0));
  return weights;
}

bool all_zero(const std::vector<double>& values) noexcept {
  return std::all_of(values.begin(), values.end(), [](double x) { return x == 0.0; });
}

// Objects with equal keys share one prototype (one BVH); a deforming object has its own.
std::string prototype_key(const Scene& scene, std::size_t object_index) {
  const SceneObject& object = scene.objects[object_index];
  const ShapeSpec& shape = object.shape;
  switch (shape.kind) {
    case ShapeSpec::Kind::sphere: return fmt::format("sphere {}", shape.radius);
    case ShapeSpec::Kind::box: return fmt::format("box {} {} {}", shape.box_size.x, shape.box_size.y, shape.box_size.z);
    case ShapeSpec::Kind::plane: return fmt::format("plane {} {}", shape.plane_size.x, shape.plane_size.y);
    case ShapeSpec::Kind::cylinder: return fmt::format("cylinder {} {}", shape.radius, shape.height);
    case ShapeSpec::Kind::mesh: return "mesh " + shape.mesh_file;
    case ShapeSpec::Kind::none: return {};
    case ShapeSpec::Kind::asset_mesh: {
      const std::string mesh =
          fmt::format("{} (asset mesh {})", scene.meshes[shape.asset_mesh]->name, shape.asset_mesh);
      if (deforms(object)) return fmt::format("{} of {}", mesh, object.name);
      const std::vector<double> weights = fixed_weights(object);
      return all_zero(weights) ? mesh : fmt::format("{} weights {}", mesh, fmt::join(weights, " "));
    }
  }
  return {};
}

world::Prototype asset_prototype(const Scene& scene, const SceneObject& object) {
  const gltf::Mesh& mesh = *scene.meshes[object.shape.asset_mesh];
  world::Prototype prototype = mesh.rest;
  prototype.deforming = deforms(object);
  const std::vector<double> weights = fixed_weights(object);
  if (!prototype.deforming && !all_zero(weights)) {
    MeshVertices baked = morphed(mesh, weights);
    prototype.mesh.positions = std::move(baked.positions);
    prototype.mesh.normals = std::move(baked.normals);
  }
  return prototype;
}

world::Prototype make_prototype(const Scene& scene, std::size_t object_index) {
  const SceneObject& object = scene.objects[object_index];
  const ShapeSpec& shape = object.shape;
  switch (shape.kind) {
    case ShapeSpec::Kind::sphere: return world::make_sphere(shape.radius);
    case ShapeSpec::Kind::box: return world::make_box(shape.box_size);
    case ShapeSpec::Kind::plane: return world::make_plane(shape.plane_size);
    case ShapeSpec::Kind::cylinder: return world::make_cylinder(shape.radius, shape.height);
    case ShapeSpec::Kind::mesh: try { return load_obj_mesh(shape.mesh_file);
      } catch (const std::exception& e) {
        throw SceneError(scene.file, fmt::format("/objects/{}/file", object_index), {},
                         fmt::format("cannot load mesh: {}", e.what()));
      }
    case ShapeSpec::Kind::asset_mesh: return asset_prototype(scene, object);
    case ShapeSpec::Kind::none: break;
  }
  return {};
}

// The object's own transform at t: its pivot placed at its position, rotated and scaled about it.
glm::dmat4 local_transform(const Scene& scene, const SceneObject& object, double t) noexcept {
  if (object.matrix) return *object.matrix;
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

bool is_finite(const glm::dmat4& m) noexcept {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) return false;
    }
  }
  return true;
}

bool is_finite(const MeshVertices& vertices) noexcept {
  constexpr float limit = 1e30f;
  return std::all_of(vertices.positions.begin(), vertices.positions.end(), [&](glm::vec3 p) {
    return std::abs(p.x) < limit && std::abs(p.y) < limit && std::abs(p.z) < limit;
  });
}

// A node light at its object's origin, shining down its −Z; nothing when the transform is degenerate.
std::optional<world::Light> placed_light(const NodeLight& node_light, const glm::dmat4& world) noexcept {
  world::Light light = node_light.light;
  light.position = glm::dvec3(world[3]);
  light.direction = -glm::dvec3(world[2]);
  const double length = glm::length(light.direction);
  if (!is_finite(world) || !(length > 1e-12)) return std::nullopt;
  light.direction /= length;
  return light;
}

void add_curve_knots(const anim::Curve* curve, std::vector<double>& times) {
  if (curve == nullptr) return;
  for (const anim::Knot& knot : curve->knots()) times.push_back(knot.time);
}

void add_channel_knots(const anim::Vec3Channel& channel, std::vector<double>& times) {
  if (!channel.timing.empty()) return;
  for (int axis = 0; axis < 3; ++axis) {
    if (channel.component(axis).timing.empty()) add_curve_knots(channel.component(axis).curve(), times);
  }
}

}  // namespace

bool deforms(const SceneObject& object) noexcept {
  if (!object.deformer || object.shape.kind != ShapeSpec::Kind::asset_mesh) return false;
  if (object.deformer->skin) return true;
  return std::any_of(object.deformer->weights.begin(), object.deformer->weights.end(),
                     [](const anim::ScalarChannel& w) { return !w.is_constant(); });
}

ScenePrototypes build_prototypes(const Scene& scene) {
  ScenePrototypes result;
  std::map<std::string, std::uint32_t> index_by_key;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].shape.kind == ShapeSpec::Kind::none) {
      result.object_prototype.push_back(ScenePrototypes::no_prototype);
      continue;
    }
    const std::string key = prototype_key(scene, i);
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
  // Every object's own transform depends on nothing else (anim's evaluation is const), so they are
  // evaluated in parallel; the products with the parents follow in order, parents first.
  const std::vector<std::size_t>& order = scene.evaluation_order;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, order.size(), objects_per_task),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t k = range.begin(); k != range.end(); ++k)
                        world[order[k]] = local_transform(scene, scene.objects[order[k]], t);
                    });
  for (const std::size_t i : order) {
    if (const auto& parent = scene.objects[i].parent) world[i] = world[*parent] * world[i];
  }
  return world;
}

glm::dmat4 world_transform(const Scene& scene, std::size_t object, double t) noexcept {
  const SceneObject& o = scene.objects[object];
  const glm::dmat4 local = local_transform(scene, o, t);
  return o.parent ? world_transform(scene, *o.parent, t) * local : local;
}

std::vector<double> motion_breakpoints(const Scene& scene, std::size_t object) {
  std::vector<double> times;
  for (std::optional<std::size_t> i = object; i; i = scene.objects[*i].parent) {
    const SceneObject& o = scene.objects[*i];
    if (const auto* keyed = std::get_if<anim::Vec3Channel>(&o.position)) add_channel_knots(*keyed, times);
    add_channel_knots(o.scale, times);
    if (o.rotation && anim::timing_of(*o.rotation).empty()) {
      if (const auto* q = std::get_if<anim::QuaternionRotation>(&*o.rotation); q != nullptr && q->curve()) {
        for (const anim::QuaternionKey& key : q->curve()->keys()) times.push_back(key.time);
      } else if (const auto* hinge = std::get_if<anim::HingeRotation>(&*o.rotation)) {
        if (hinge->angle_degrees().timing.empty()) add_curve_knots(hinge->angle_degrees().curve(), times);
      } else if (const auto* euler = std::get_if<anim::EulerRotation>(&*o.rotation)) {
        for (const anim::ScalarChannel& angle : euler->angles_degrees())
          if (angle.timing.empty()) add_curve_knots(angle.curve(), times);
      }
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

double seconds_at(const Scene& scene, double frame) noexcept {
  return (scene.from_asset ? frame : frame - scene.frame_start) / scene.fps;
}

std::vector<double> morph_weights(const Scene& scene, std::size_t object_index, double t) {
  const SceneObject& object = scene.objects[object_index];
  std::vector<double> weights;
  if (!object.deformer) return weights;
  for (const anim::ScalarChannel& w : object.deformer->weights)
    weights.push_back(w.evaluate(timing_parameter(scene, w.timing, t)));
  return weights;
}

MeshVertices deformed_vertices(const Scene& scene, std::size_t object_index, const std::vector<glm::dmat4>& world,
                               double t) {
  const SceneObject& object = scene.objects[object_index];
  const gltf::Mesh& mesh = *scene.meshes[object.shape.asset_mesh];
  MeshVertices vertices = morphed(mesh, morph_weights(scene, object_index, t));
  if (object.deformer->skin) {
    const SceneSkin& skin = scene.skins[*object.deformer->skin];
    std::vector<glm::dmat4> joint_world;
    for (const std::size_t joint : skin.joints) joint_world.push_back(world[joint]);
    skin_vertices(mesh.skin, joint_matrices(joint_world, skin.inverse_bind_matrices), vertices);
  }
  return vertices;
}

world::CameraPose camera_pose(const Scene& scene, double t) noexcept {
  world::CameraPose pose;
  pose.projection = scene.camera.projection;
  if (scene.camera.node) {
    // glTF cameras look down their node's −Z, +Y up.
    const glm::dmat4 world = world_transform(scene, *scene.camera.node, t);
    pose.position = glm::dvec3(world[3]);
    pose.look_at = pose.position - glm::dvec3(world[2]);
    pose.up = glm::dvec3(world[1]);
  } else {
    pose.position = evaluate_point(scene, scene.camera.position, t);
    pose.look_at = evaluate_point(scene, scene.camera.look_at, t);
    pose.up = scene.camera.up;
  }
  pose.fov_y_degrees = scene.camera.fov_y_degrees;
  pose.view_height = scene.camera.view_height;
  pose.near_clip = scene.camera.near_clip;
  return pose;
}

world::FrameDescription describe_frame(const Scene& scene, const ScenePrototypes& prototypes, double frame,
                                       double shutter, std::vector<std::size_t>* instance_objects) {
  if (instance_objects != nullptr) instance_objects->clear();
  world::FrameDescription description;
  description.camera = camera_pose(scene, frame);
  description.lights = scene.lights;
  description.background = scene.background;
  const std::vector<glm::dmat4> open = world_transforms(scene, frame);
  const std::vector<glm::dmat4> shutter_close =
      shutter > 0 ? world_transforms(scene, frame + shutter) : std::vector<glm::dmat4>();
  const std::vector<glm::dmat4>& close = shutter > 0 ? shutter_close : open;  // no copy without blur
  for (const NodeLight& node_light : scene.node_lights) {
    if (const auto light = placed_light(node_light, open[node_light.object])) description.lights.push_back(*light);
  }
  description.instances.reserve(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    const std::uint32_t prototype = prototypes.object_prototype[i];
    if (prototype == ScenePrototypes::no_prototype) continue;
    world::Instance instance;
    instance.prototype = prototype;
    instance.transform_open = open[i];
    instance.transform_close = close[i];
    if (deforms(object)) {
      MeshVertices vertices = deformed_vertices(scene, i, open, frame);
      if (!is_finite(vertices)) continue;  // joints gone to infinity: nothing to draw this frame
      // Deformation is not motion-blurred: the frame's shape, sharp.
      if (object.deformer->skin) instance.transform_open = instance.transform_close = glm::dmat4(1.0);
      description.deformed.push_back({prototype, std::move(vertices.positions), std::move(vertices.normals)});
    }
    // What the renderer cannot place is left out of this frame (a scale passing through 0); a
    // skinned mesh is placed by its joints, its own node's transform does not matter.
    if (!world::is_renderable_transform(instance.transform_open) ||
        !world::is_renderable_transform(instance.transform_close))
      continue;
    instance.color = object.color.evaluate(timing_parameter(scene, object.color.timing, frame));
    description.instances.push_back(instance);
    if (instance_objects != nullptr) instance_objects->push_back(i);
  }
  return description;
}

}  // namespace pace::scene
