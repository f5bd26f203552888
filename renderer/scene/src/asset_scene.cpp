#include "pace/scene/asset_scene.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "asset_framing.h"
#include "pace/gltf/asset_error.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/world/camera.h"
#include "pace/world/look_at.h"
#include "pace/world/render_limits.h"

namespace pace::scene {
namespace {

constexpr int default_width = 640;
constexpr int max_frame = 1000000;  // as for scene files

// The played channels of each node, the later animation (then channel) winning a property twice
// targeted.
struct NodeChannels {
  const gltf::Channel* translation = nullptr;
  const gltf::Channel* rotation = nullptr;
  const gltf::Channel* scale = nullptr;
  const gltf::Channel* weights = nullptr;
};

std::map<std::size_t, NodeChannels> played_channels(const gltf::Asset& asset,
                                                    const std::vector<std::size_t>& animations,
                                                    std::vector<std::string>& warnings) {
  std::map<std::size_t, NodeChannels> channels;
  for (const std::size_t a : animations) {
    for (const gltf::Channel& channel : asset.animations[a].channels) {
      NodeChannels& node = channels[channel.node];
      const gltf::Channel** slot = channel.path == gltf::TargetPath::translation ? &node.translation
                                   : channel.path == gltf::TargetPath::rotation  ? &node.rotation
                                   : channel.path == gltf::TargetPath::scale     ? &node.scale
                                                                                 : &node.weights;
      if (*slot != nullptr) {
        const std::string warning =
            fmt::format("{}: {} and {} animate the same property of node {}; the later one plays", asset.file,
                        (*slot)->pointer, channel.pointer, channel.node);
        if (std::find(warnings.begin(), warnings.end(), warning) == warnings.end()) warnings.push_back(warning);
      }
      *slot = &channel;
    }
  }
  return channels;
}

// Nodes of the asset's scene depth first, in the order of the scene's roots and each node's children.
std::vector<std::size_t> scene_order(const gltf::Asset& asset) {
  std::vector<std::size_t> order;
  std::vector<std::size_t> stack(asset.scene_nodes.rbegin(), asset.scene_nodes.rend());
  while (!stack.empty()) {
    const std::size_t node = stack.back();
    stack.pop_back();
    order.push_back(node);
    const std::vector<std::size_t>& children = asset.nodes[node].children;
    stack.insert(stack.end(), children.rbegin(), children.rend());
  }
  return order;
}

SceneObject node_object(const gltf::Asset& asset, std::size_t node_index, const NodeChannels* channels,
                        const std::string& prefix, std::size_t mesh_offset) {
  const gltf::Node& node = asset.nodes[node_index];
  SceneObject object;
  object.name = prefix + node.object_name;
  object.from_asset = true;
  object.color = anim::Vec3Channel(glm::dvec3(1.0));  // the materials colour asset meshes
  object.shape.kind = ShapeSpec::Kind::none;
  const gltf::Mesh* mesh = node.mesh ? asset.meshes[*node.mesh].get() : nullptr;
  if (mesh != nullptr) {
    object.shape.kind = ShapeSpec::Kind::asset_mesh;
    object.shape.asset_mesh = mesh_offset + *node.mesh;
  }
  object.matrix = node.matrix;
  object.position =
      channels && channels->translation ? PointMotion(*channels->translation->vector) : PointMotion(node.translation);
  object.rotation = channels && channels->rotation ? anim::QuaternionRotation(*channels->rotation->rotation)
                                                   : anim::QuaternionRotation(node.rotation);
  object.scale = channels && channels->scale ? *channels->scale->vector : anim::Vec3Channel(node.scale);
  if (mesh != nullptr && (node.skin || !mesh->targets.empty())) {
    Deformer deformer;
    if (channels && channels->weights) {
      deformer.weights = channels->weights->weights;
    } else {
      for (const double w : node.weights.empty() ? mesh->default_weights : node.weights)
        deformer.weights.emplace_back(w);
    }
    object.deformer = std::move(deformer);
  }
  return object;
}

world::Light key_light(const world::CameraPose& pose) {
  // From behind the camera's left shoulder, above: towards the light = back + up + left.
  const world::LookAtBasis view = world::look_at_basis(pose.position, pose.look_at, pose.up);
  world::Light light;
  light.type = world::Light::Type::directional;
  light.direction = -glm::normalize(-view.forward + 0.9 * view.up - 0.6 * view.right);
  light.intensity = 0.8;
  return light;
}

const gltf::Camera& camera_of(const gltf::Asset& asset, const Scene& scene, std::size_t object,
                              const PlacedAsset& placed) {
  for (std::size_t n = 0; n < placed.node_objects.size(); ++n) {
    if (placed.node_objects[n] == object) return asset.cameras[*asset.nodes[n].camera];
  }
  throw std::logic_error("camera_of: " + scene.objects[object].name + " is not a camera node");
}

std::optional<std::size_t> chosen_camera(const gltf::Asset& asset, const Scene& scene, const PlacedAsset& placed,
                                         const std::string& name) {
  if (name.empty()) {
    if (placed.camera_objects.empty()) return std::nullopt;
    return placed.camera_objects.front();
  }
  for (const std::size_t object : placed.camera_objects)
    if (scene.objects[object].name == name) return object;
  for (const std::size_t object : placed.camera_objects)
    if (camera_of(asset, scene, object, placed).name == name) return object;
  std::vector<std::string> names;
  for (const std::size_t object : placed.camera_objects) names.push_back("\"" + scene.objects[object].name + "\"");
  throw gltf::AssetError(asset.file, "--camera",
                         fmt::format("no camera node or camera named \"{}\" ({})", name,
                                     names.empty() ? "the asset has no camera"
                                                   : fmt::format("its camera nodes: {}", fmt::join(names, ", "))));
}

void set_camera(Scene& scene, const gltf::Camera& camera, std::size_t object) {
  SceneCamera& result = scene.camera;
  result.node = object;
  result.projection = camera.projection;
  result.fov_y_degrees = camera.yfov_degrees;
  result.view_height = 2 * camera.ymag;
  result.near_clip = camera.znear;
  result.aspect_ratio = camera.projection == world::CameraPose::Projection::orthographic
                            ? std::optional<double>(camera.xmag / camera.ymag)
                            : camera.aspect_ratio;
}

// Every frame of the range must be drawable: the camera's node never degenerate.
void check_camera_poses(const Scene& scene, const gltf::Asset& asset) {
  for (int frame = scene.frame_start; frame <= scene.frame_end; ++frame) {
    try {
      world::Camera(camera_pose(scene, frame), scene.image.width, scene.image.height);
    } catch (const std::invalid_argument& e) {
      throw gltf::AssetError(asset.file, fmt::format("camera node \"{}\"", scene.objects[*scene.camera.node].name),
                             fmt::format("at frame {}: {}", frame, e.what()));
    }
  }
}

}  // namespace

std::vector<std::size_t> played_animations(const gltf::Asset& asset, const std::string& selection) {
  std::vector<std::size_t> all;
  for (std::size_t a = 0; a < asset.animations.size(); ++a) all.push_back(a);
  if (selection.empty()) return all;
  for (std::size_t a = 0; a < asset.animations.size(); ++a)
    if (asset.animations[a].name == selection) return {a};
  const bool whole = !selection.empty() && selection.size() < 10 &&
                     std::all_of(selection.begin(), selection.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (whole && std::stoul(selection) < asset.animations.size()) return {std::stoul(selection)};
  std::vector<std::string> names;
  for (std::size_t a = 0; a < asset.animations.size(); ++a)
    names.push_back(fmt::format("{} \"{}\"", a, asset.animations[a].name));
  throw std::invalid_argument(
      fmt::format("no animation named \"{}\"{} ({})", selection, whole ? " nor of that index" : "",
                  names.empty() ? "the asset has none" : fmt::format("the asset has {}", fmt::join(names, ", "))));
}

PlacedAsset place_asset(Scene& scene, const gltf::Asset& asset, const std::vector<std::size_t>& animations,
                        const std::string& prefix, std::optional<std::size_t> parent, bool with_lights) {
  const std::map<std::size_t, NodeChannels> channels = played_channels(asset, animations, scene.warnings);
  for (const std::string& warning : asset.warnings) scene.warnings.push_back(asset.file + ": " + warning);
  const std::size_t mesh_offset = scene.meshes.size();
  scene.meshes.insert(scene.meshes.end(), asset.meshes.begin(), asset.meshes.end());

  PlacedAsset placed;
  placed.node_objects.assign(asset.nodes.size(), std::nullopt);
  const std::vector<std::size_t> order = scene_order(asset);
  std::vector<bool> in_scene(asset.nodes.size(), false);
  for (const std::size_t node : order) in_scene[node] = true;
  std::map<std::string, std::size_t> taken;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) taken[scene.objects[i].name] = i;
  // Objects in node index order (pace speed lists them so); parents first in evaluation order.
  for (std::size_t node = 0; node < asset.nodes.size(); ++node) {
    if (!in_scene[node]) continue;
    const auto found = channels.find(node);
    SceneObject object =
        node_object(asset, node, found == channels.end() ? nullptr : &found->second, prefix, mesh_offset);
    if (taken.contains(object.name)) {
      throw std::invalid_argument(
          fmt::format("node {} would be object \"{}\", a name already taken", node, object.name));
    }
    taken[object.name] = scene.objects.size();
    placed.node_objects[node] = scene.objects.size();
    scene.objects.push_back(std::move(object));
  }
  for (const std::size_t node : order) {
    const std::size_t object = *placed.node_objects[node];
    const auto node_parent = asset.nodes[node].parent;
    scene.objects[object].parent = node_parent ? placed.node_objects[*node_parent] : parent;
    // Animated: a played channel targets it, or its parent is animated (parents come first here).
    const bool own = channels.contains(node);
    scene.objects[object].animated = own || (node_parent && scene.objects[*placed.node_objects[*node_parent]].animated);
    scene.evaluation_order.push_back(object);
    if (asset.nodes[node].camera) placed.camera_objects.push_back(object);
    if (with_lights && asset.nodes[node].light)
      scene.node_lights.push_back({asset.lights[*asset.nodes[node].light].light, object});
  }
  // Skins: their joints as objects.
  std::map<std::size_t, std::size_t> skin_index;
  for (const std::size_t node : order) {
    const gltf::Node& source = asset.nodes[node];
    SceneObject& object = scene.objects[*placed.node_objects[node]];
    if (!source.skin || !object.deformer) continue;
    auto [slot, is_new] = skin_index.try_emplace(*source.skin, scene.skins.size());
    if (is_new) {
      const gltf::Skin& skin = asset.skins[*source.skin];
      SceneSkin result;
      result.inverse_bind_matrices = skin.inverse_bind_matrices;
      for (std::size_t k = 0; k < skin.joints.size(); ++k) {
        if (!placed.node_objects[skin.joints[k]]) {
          throw std::invalid_argument(
              fmt::format("/skins/{}/joints/{}: node {} is not in the scene shown", *source.skin, k, skin.joints[k]));
        }
        result.joints.push_back(*placed.node_objects[skin.joints[k]]);
      }
      scene.skins.push_back(std::move(result));
    }
    object.deformer->skin = slot->second;
  }
  return placed;
}

Scene scene_from_asset(const gltf::Asset& asset, const AssetOptions& options) {
  Scene scene;
  scene.file = asset.file;
  scene.fps = asset.fps;
  scene.from_asset = true;
  std::vector<std::size_t> animations;
  try {
    animations = played_animations(asset, options.animation);
  } catch (const std::invalid_argument& e) {
    throw gltf::AssetError(asset.file, "--animation", e.what());
  }
  PlacedAsset placed;
  try {
    placed = place_asset(scene, asset, animations, "", std::nullopt, true);
  } catch (const std::invalid_argument& e) {
    throw gltf::AssetError(asset.file, "", e.what());
  }

  // Frames: round(t_min · fps) … round(t_max · fps) of the animations played (keys are in frames).
  bool any = false;
  double first = 0, last = 0;
  for (const std::size_t a : animations) {
    if (asset.animations[a].channels.empty()) continue;
    first = any ? std::min(first, asset.animations[a].start_frame) : asset.animations[a].start_frame;
    last = any ? std::max(last, asset.animations[a].end_frame) : asset.animations[a].end_frame;
    any = true;
  }
  scene.frame_start = static_cast<int>(std::clamp(std::round(first), double(-max_frame), double(max_frame)));
  scene.frame_end = static_cast<int>(std::clamp(std::round(last), double(-max_frame), double(max_frame)));

  const std::optional<std::size_t> camera = chosen_camera(asset, scene, placed, options.camera);
  double aspect = 16.0 / 9.0;
  if (camera) {
    set_camera(scene, camera_of(asset, scene, *camera, placed), *camera);
    if (scene.camera.aspect_ratio) aspect = *scene.camera.aspect_ratio;
  } else {
    scene.camera = framing_camera(scene, aspect);
  }
  scene.image.width = default_width;
  scene.image.height = std::clamp(static_cast<int>(std::lround(default_width / aspect)), 1, world::max_image_side);
  if (camera) check_camera_poses(scene, asset);

  if (scene.node_lights.empty()) {
    scene.lights.push_back(key_light(camera_pose(scene, scene.frame_start)));
    world::Light ambient;
    ambient.intensity = 0.2;
    scene.lights.push_back(ambient);
  }
  return scene;
}

}  // namespace pace::scene
