#include "pace/export/gltf_export.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>

#include <fmt/core.h>
#include <tiny_gltf.h>
#include <glm/trigonometric.hpp>

#include "asset_export.h"
#include "gltf_buffer.h"
#include "key_sampler.h"
#include "motion_keys.h"
#include "pace/base/atomic_file.h"
#include "pace/base/input_error.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/world/look_at.h"
#include "pace/world/shapes.h"
#include "tessellation.h"

namespace pace::exporter {
namespace {

using Value = tinygltf::Value;

std::vector<double> frame_times(const scene::Scene& scene) {
  std::vector<double> frames;
  for (int frame = scene.frame_start; frame <= scene.frame_end; ++frame) frames.push_back(frame);
  return frames;
}

Value number_array(std::initializer_list<double> numbers) {
  Value::Array array;
  for (const double x : numbers) array.emplace_back(x);
  return Value(std::move(array));
}

Value vec3_value(glm::dvec3 v) { return number_array({v.x, v.y, v.z}); }

// The radius of a sphere about the object-space origin that holds the shape (0: nothing to draw).
double bounding_radius(const scene::ShapeSpec& shape, const scene::ScenePrototypes& prototypes, std::size_t object) {
  const std::uint32_t index = prototypes.object_prototype[object];
  if (index == scene::ScenePrototypes::no_prototype) return 0.0;
  const world::Prototype& prototype = prototypes.prototypes[index];
  switch (shape.kind) {
    case scene::ShapeSpec::Kind::sphere: return shape.radius;
    case scene::ShapeSpec::Kind::cylinder: return std::hypot(shape.radius, 0.5 * shape.height);
    default: break;
  }
  double radius = 0.0;
  for (const glm::vec3& p : prototype.mesh.positions) radius = std::max(radius, static_cast<double>(glm::length(p)));
  return radius;
}

// Accessors of one tessellated shape, shared by every mesh that uses it.
struct Geometry {
  int positions = -1;
  int normals = -1;  // -1: none (glTF then shades flat)
  int indices = -1;
  int triangles = 0;
};

class Exporter {
 public:
  Exporter(const scene::Scene& scene, GltfExport& result)
      : scene_(scene),
        result_(result),
        frames_(frame_times(scene)),
        buffer_(model_),
        assets_(scene, model_, buffer_, result.notes) {}

  std::vector<unsigned char> run(GltfContainer container) {
    model_.asset.version = "2.0";
    model_.asset.generator = std::string("pace ") + PACE_VERSION;
    add_objects();
    add_camera();
    add_lights();
    add_animation();
    add_scene();
    assets_.declare_extensions();
    buffer_.finish();
    result_.nodes = static_cast<int>(model_.nodes.size());
    return serialise_model(model_, container == GltfContainer::binary);
  }

 private:
  void note(std::string line) { result_.notes.push_back(std::move(line)); }

  int add_node(tinygltf::Node node) {
    model_.nodes.push_back(std::move(node));
    return static_cast<int>(model_.nodes.size() - 1);
  }

  void set_static_trs(tinygltf::Node& node, const NodeMotion& motion) {
    if (motion.translation != glm::dvec3(0.0))
      node.translation = {motion.translation.x, motion.translation.y, motion.translation.z};
    const glm::dquat q = glm::normalize(motion.rotation);
    if (q != glm::dquat(1.0, 0.0, 0.0, 0.0)) node.rotation = {q.x, q.y, q.z, q.w};
    if (motion.scale != glm::dvec3(1.0)) node.scale = {motion.scale.x, motion.scale.y, motion.scale.z};
  }

  Geometry& geometry_for(const std::string& key, const world::Prototype& prototype) {
    auto found = geometry_.find(key);
    if (found != geometry_.end()) return found->second;
    const world::TriangleMesh& mesh = prototype.mesh;
    Geometry geometry;
    geometry.positions = buffer_.add_vertices(mesh.positions, true);
    if (!mesh.normals.empty()) geometry.normals = buffer_.add_vertices(mesh.normals, false);
    geometry.indices = buffer_.add_indices(mesh.indices);
    geometry.triangles = static_cast<int>(mesh.indices.size() / 3);
    return geometry_.emplace(key, geometry).first->second;
  }

  // The mesh of object i: spheres and cylinders at the segment count their silhouettes need.
  const Geometry& object_geometry(std::size_t i, const scene::ScenePrototypes& prototypes, double pixels_per_unit) {
    const scene::SceneObject& object = scene_.objects[i];
    const scene::ShapeSpec& shape = object.shape;
    if (shape.kind != scene::ShapeSpec::Kind::sphere && shape.kind != scene::ShapeSpec::Kind::cylinder)
      return geometry_for(fmt::format("prototype {}", prototypes.object_prototype[i]),
                          prototypes.prototypes[prototypes.object_prototype[i]]);
    const double radius_pixels = shape.radius * pixels_per_unit;
    const bool sphere = shape.kind == scene::ShapeSpec::Kind::sphere;
    const int segments = sphere ? sphere_segments(radius_pixels, silhouette_tolerance_pixels)
                                : circle_segments(radius_pixels, silhouette_tolerance_pixels);
    const double depth_pixels =
        radius_pixels * (sphere ? sphere_mesh_depth(segments) : 1.0 - std::cos(std::numbers::pi / segments));
    if (!(depth_pixels <= silhouette_tolerance_pixels))
      note(
          fmt::format("/objects/{} ({}): comes so close to the camera that {} segments (the most written) leave its "
                      "silhouette more than {} px from the true shape",
                      i, object.name, segments, silhouette_tolerance_pixels));
    const std::string key =
        fmt::format("{} {} {} {}", sphere ? "sphere" : "cylinder", shape.radius, shape.height, segments);
    if (const auto found = geometry_.find(key); found != geometry_.end()) return found->second;
    return geometry_for(key, sphere ? world::make_sphere_mesh(shape.radius, segments)
                                    : world::make_cylinder(shape.radius, shape.height, segments));
  }

  int add_material(std::size_t i) {
    const scene::SceneObject& object = scene_.objects[i];
    const double first = frames_.front();
    const glm::dvec3 colour = object.color.evaluate(scene::timing_parameter(scene_, object.color.timing, first));
    if (!object.color.is_constant())
      note(
          fmt::format("/objects/{} ({}): its colour is animated; written as its colour at frame {} (tinygltf 2.7 "
                      "cannot write KHR_animation_pointer channels)",
                      i, object.name, scene_.frame_start));
    tinygltf::Material material;
    material.name = object.name;
    const glm::dvec3 albedo = glm::clamp(colour, 0.0, 1.0);
    material.pbrMetallicRoughness.baseColorFactor = {albedo.r, albedo.g, albedo.b, 1.0};
    material.pbrMetallicRoughness.metallicFactor = 0.0;  // pace shades Lambert: a rough dielectric
    material.pbrMetallicRoughness.roughnessFactor = 1.0;
    material.doubleSided = true;  // pace shades both sides of every surface
    model_.materials.push_back(std::move(material));
    return static_cast<int>(model_.materials.size() - 1);
  }

  // The mesh of a scene-file shape, with a material of the object's colour.
  int shape_mesh(std::size_t i, const scene::ScenePrototypes& prototypes, double pixel_scale) {
    const Geometry& geometry = object_geometry(i, prototypes, pixel_scale);
    result_.triangles += geometry.triangles;
    tinygltf::Primitive primitive;
    primitive.attributes["POSITION"] = geometry.positions;
    if (geometry.normals >= 0) primitive.attributes["NORMAL"] = geometry.normals;
    primitive.indices = geometry.indices;
    primitive.material = add_material(i);
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh mesh;
    mesh.name = scene_.objects[i].name;
    mesh.primitives.push_back(std::move(primitive));
    model_.meshes.push_back(std::move(mesh));
    return static_cast<int>(model_.meshes.size() - 1);
  }

  // The mesh of an asset node, as its file has it (asset_export.h).
  int asset_mesh(std::size_t i) {
    const int mesh = assets_.mesh(i);
    const scene::ShapeSpec& shape = scene_.objects[i].shape;
    if (mesh >= 0 && shape.kind == scene::ShapeSpec::Kind::asset_mesh && scene_.meshes[shape.asset_mesh])
      result_.triangles += static_cast<int>(scene_.meshes[shape.asset_mesh]->rest.mesh.indices.size() / 3);
    return mesh;
  }

  // Morph weights as pace plays them: the first frame's on the node, keys when they move.
  std::optional<KeyTrack> set_weights(tinygltf::Node& node, const scene::Deformer& deformer) {
    if (deformer.weights.empty()) return std::nullopt;
    WeightMotion weights = weight_motion(scene_, deformer.weights, frames_);
    node.weights = weights.first;
    return std::move(weights.keys);
  }

  void add_objects() {
    const scene::ScenePrototypes prototypes = scene::build_prototypes(scene_);
    std::vector<double> radius;
    for (std::size_t i = 0; i < scene_.objects.size(); ++i)
      radius.push_back(bounding_radius(scene_.objects[i].shape, prototypes, i));
    object_radius_ = radius;
    const std::vector<double> pixel_scale = object_pixel_scales(scene_, radius, frames_);
    std::vector<int> holder(scene_.objects.size(), -1);  // the node that carries the mesh and children
    for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
      const scene::SceneObject& object = scene_.objects[i];
      const int mesh_index = assets_.is_asset_node(i) ? asset_mesh(i)
                             : object.shape.kind == scene::ShapeSpec::Kind::none
                                 ? -1  // a transform alone: the object that places an asset
                                 : shape_mesh(i, prototypes, pixel_scale[i]);
      NodeMotion motion = object_motion(scene_, object, frames_);
      tinygltf::Node node;
      node.name = object.name;
      if (object.matrix) {
        // A glTF node's fixed `matrix` (nothing animates such a node).
        for (int c = 0; c < 4; ++c)
          for (int r = 0; r < 4; ++r) node.matrix.push_back((*object.matrix)[c][r]);
      } else {
        set_static_trs(node, motion);
      }
      std::optional<KeyTrack> weight_keys;
      if (object.deformer && mesh_index >= 0) weight_keys = set_weights(node, *object.deformer);
      const int outer = add_node(std::move(node));
      holder[i] = outer;
      if (object.pivot != glm::dvec3(0.0)) {
        // translate(−pivot) below the TRS node: rotation and scale turn about the pivot.
        tinygltf::Node pivot;
        pivot.name = object.name + "/pivot";
        pivot.translation = {-object.pivot.x, -object.pivot.y, -object.pivot.z};
        holder[i] = add_node(std::move(pivot));
        model_.nodes[outer].children.push_back(holder[i]);
      }
      model_.nodes[holder[i]].mesh = mesh_index;
      if (!object.matrix) node_motion_.emplace_back(outer, std::move(motion));
      if (weight_keys) node_weights_.emplace_back(outer, std::move(*weight_keys));
      object_node_.push_back(outer);
    }
    assets_.link_skins(object_node_);
    // Parents come before children in evaluation order, but any order links the same way.
    for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
      const auto& parent = scene_.objects[i].parent;
      if (parent)
        model_.nodes[holder[*parent]].children.push_back(object_node_[i]);
      else
        roots_.push_back(object_node_[i]);
    }
  }

  // Near and far planes for rasterisers (pace's rays have none): far beyond everything, near a
  // hundredth of the camera's closest distance to what it looks at.
  std::pair<double, double> clip_planes() const {
    double nearest_view = std::numeric_limits<double>::infinity();
    double farthest = 0.0;
    for (const double t : frames_) {
      const world::CameraPose pose = scene::camera_pose(scene_, t);
      nearest_view = std::min(nearest_view, glm::length(pose.look_at - pose.position));
      const std::vector<glm::dmat4> world = scene::world_transforms(scene_, t);
      for (std::size_t i = 0; i < world.size(); ++i) {
        const double reach = glm::length(glm::dmat3(world[i]) * glm::dvec3(object_radius_[i]));
        farthest = std::max(farthest, glm::length(glm::dvec3(world[i][3]) - pose.position) + reach);
      }
    }
    const double znear = 0.01 * nearest_view;
    return {znear, std::max(2.0 * farthest, 100.0 * znear)};
  }

  void add_camera() {
    const auto [znear, zfar] = clip_planes();
    const std::optional<std::size_t> camera_object = scene_.camera.node;
    tinygltf::Camera camera;
    camera.name = "camera";
    const double aspect = static_cast<double>(scene_.image.width) / scene_.image.height;
    if (scene_.camera.projection == world::CameraPose::Projection::perspective) {
      camera.type = "perspective";
      camera.perspective.yfov = glm::radians(scene_.camera.fov_y_degrees);
      camera.perspective.aspectRatio = aspect;
      camera.perspective.znear = znear;
      camera.perspective.zfar = zfar;
    } else {
      camera.type = "orthographic";
      camera.orthographic.ymag = 0.5 * scene_.camera.view_height;  // glTF: half the view's height
      camera.orthographic.xmag = camera.orthographic.ymag * aspect;
      camera.orthographic.znear = 0.0;
      camera.orthographic.zfar = zfar;
    }
    model_.cameras.push_back(std::move(camera));
    if (camera_object) {
      // An asset's camera node: its node (written with the asset's nodes) carries the camera.
      model_.nodes[static_cast<std::size_t>(object_node_[*camera_object])].camera = 0;
      return;
    }
    NodeMotion motion = camera_motion(scene_, frames_);
    tinygltf::Node node;
    node.name = "camera";
    node.camera = 0;
    set_static_trs(node, motion);
    const int index = add_node(std::move(node));
    node_motion_.emplace_back(index, std::move(motion));
    roots_.push_back(index);
  }

  void add_lights() {
    for (std::size_t i = 0; i < scene_.lights.size(); ++i) {
      const world::Light& light = scene_.lights[i];
      if (light.type == world::Light::Type::ambient) {
        ambient_ += light.color * light.intensity;
        note(
            fmt::format("/lights/{}: an ambient light has no glTF counterpart; kept only in the scene's extras "
                        "(pace.ambient)",
                        i));
        continue;
      }
      // pace adds albedo × colour × intensity × cos θ (/ d²); a glTF renderer's Lambert BRDF is
      // albedo / π times illuminance (lux, or candela / d²): intensity π × pace's gives the same.
      // Colours stay within [0, 1]: a brighter one moves its excess into the intensity.
      const double brightest = std::max({light.color.r, light.color.g, light.color.b});
      const double excess = brightest > 1.0 ? brightest : 1.0;
      tinygltf::Light out;
      out.name = fmt::format("light {}", i);
      out.color = {light.color.r / excess, light.color.g / excess, light.color.b / excess};
      out.intensity = std::numbers::pi * light.intensity * excess;
      tinygltf::Node node;
      node.name = out.name;
      if (light.type == world::Light::Type::directional) {
        out.type = "directional";  // shines down its node's −Z
        const glm::dvec3 direction = glm::normalize(light.direction);
        const glm::dvec3 helper = std::abs(direction.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
        const glm::dquat q = glm::normalize(
            glm::quat_cast(world::look_at_rotation(world::look_at_basis(glm::dvec3(0.0), direction, helper))));
        node.rotation = {q.x, q.y, q.z, q.w};
      } else {
        out.type = "point";
        node.translation = {light.position.x, light.position.y, light.position.z};
      }
      model_.lights.push_back(std::move(out));
      Value::Object reference{{"light", Value(static_cast<int>(model_.lights.size() - 1))}};
      node.extensions["KHR_lights_punctual"] = Value(std::move(reference));
      roots_.push_back(add_node(std::move(node)));
    }
    for (const scene::NodeLight& light : scene_.node_lights) {
      // An asset's KHR light, on the node of its object.
      Value::Object reference{{"light", Value(assets_.light(light.object))}};
      model_.nodes[static_cast<std::size_t>(object_node_[light.object])].extensions["KHR_lights_punctual"] =
          Value(std::move(reference));
    }
  }

  // One sampler per track; every track has the scene's frames as its times, written once.
  void add_channel(const KeyTrack& track, int node, const char* path) {
    tinygltf::AnimationSampler sampler;
    write_key_sampler(track, scene_.fps, buffer_, sampler, times_accessor_);
    times_accessor_ = sampler.input;
    animation_.samplers.push_back(std::move(sampler));
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(animation_.samplers.size() - 1);
    channel.target_node = node;
    channel.target_path = path;
    animation_.channels.push_back(std::move(channel));
  }

  void add_animation() {
    for (const auto& [node, motion] : node_motion_) {
      if (motion.translation_keys) add_channel(*motion.translation_keys, node, "translation");
      if (motion.rotation_keys) add_channel(*motion.rotation_keys, node, "rotation");
      if (motion.scale_keys) add_channel(*motion.scale_keys, node, "scale");
    }
    for (const auto& [node, track] : node_weights_) add_channel(track, node, "weights");
    result_.animated_channels = static_cast<int>(animation_.channels.size());
    result_.keys_per_channel = animation_.channels.empty() ? 0 : static_cast<int>(frames_.size());
    if (animation_.channels.empty()) return;
    animation_.name = scene_name();
    model_.animations.push_back(std::move(animation_));
  }

  std::string scene_name() const {
    const std::string stem = std::filesystem::path(scene_.file).stem().string();
    return stem.empty() ? "pace" : stem;
  }

  void add_scene() {
    if (scene_.shutter > 0.0) note("shutter: motion blur has no glTF counterpart; kept only in the scene's extras");
    tinygltf::Scene scene;
    scene.name = scene_name();
    scene.nodes = roots_;
    // What glTF has no place for, for tools (or a later pace) that want it.
    Value::Object pace{
        {"fps", Value(scene_.fps)},
        {"frames", number_array({static_cast<double>(scene_.frame_start), static_cast<double>(scene_.frame_end)})},
        {"image", number_array({static_cast<double>(scene_.image.width), static_cast<double>(scene_.image.height),
                                static_cast<double>(scene_.image.samples)})},
        {"background", vec3_value(scene_.background)},
        {"ambient", vec3_value(ambient_)},
        {"shutter", Value(scene_.shutter)}};
    scene.extras = Value(Value::Object{{"pace", Value(std::move(pace))}});
    model_.scenes.push_back(std::move(scene));
    model_.defaultScene = 0;
  }

  const scene::Scene& scene_;
  GltfExport& result_;
  std::vector<double> frames_;
  tinygltf::Model model_;
  GltfBuffer buffer_;
  AssetExport assets_;
  std::map<std::string, Geometry> geometry_;
  std::vector<double> object_radius_;
  std::vector<int> object_node_;
  std::vector<int> roots_;
  std::vector<std::pair<int, NodeMotion>> node_motion_;
  std::vector<std::pair<int, KeyTrack>> node_weights_;
  int times_accessor_ = -1;  // the key times every sampler shares, once written
  tinygltf::Animation animation_;
  glm::dvec3 ambient_{0.0};
};

}  // namespace

GltfContainer gltf_container_for(const std::filesystem::path& output) {
  std::string extension = output.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".gltf") return GltfContainer::text;
  if (extension == ".glb") return GltfContainer::binary;
  throw base::InputError(fmt::format("{}: expected a .gltf or .glb file name", output.string()));
}

void write_gltf_output(const std::filesystem::path& output, std::span<const unsigned char> bytes) {
  try {
    base::write_file_atomically(output, bytes);
  } catch (const std::runtime_error& e) {
    throw base::InputError(fmt::format("cannot write the output: {}", e.what()));
  }
}

GltfExport export_gltf(const scene::Scene& scene, GltfContainer container) {
  GltfExport result;
  Exporter exporter(scene, result);
  result.bytes = exporter.run(container);
  return result;
}

}  // namespace pace::exporter
