#include "scene_graph.h"

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include <fmt/core.h>

namespace pace::gltf {
namespace {

// Node translations and scales: anything larger is not an asset in metres (nor in centimetres).
constexpr double max_transform_magnitude = 1e9;

// An optional vector of `count` finite numbers within ±`limit`.
std::vector<double> numbers(const std::vector<double>& given, std::size_t count, double limit, const std::string& where,
                            const LoadContext& context) {
  if (given.empty()) return given;
  if (given.size() != count) context.fail(where, fmt::format("expected {} numbers, got {}", count, given.size()));
  for (const double x : given) {
    if (!std::isfinite(x) || std::abs(x) > limit) {
      context.fail(where, fmt::format("expected finite numbers within ±{:g}, got {}", limit, x));
    }
  }
  return given;
}

std::optional<std::size_t> optional_index(int index, std::size_t count, const char* what, const std::string& where,
                                          const LoadContext& context) {
  if (index == -1) return std::nullopt;
  if (index < 0 || static_cast<std::size_t>(index) >= count) {
    context.fail(where, fmt::format("{} {} does not exist (there are {})", what, index, count));
  }
  return static_cast<std::size_t>(index);
}

std::optional<std::size_t> node_light(const tinygltf::Node& node, std::size_t lights, const std::string& where,
                                      const LoadContext& context) {
  const auto found = node.extensions.find("KHR_lights_punctual");
  if (found == node.extensions.end()) return std::nullopt;
  const tinygltf::Value& light = found->second.Get("light");
  if (!light.IsInt()) context.fail(where + "/extensions/KHR_lights_punctual/light", "expected a light index");
  return optional_index(light.GetNumberAsInt(), lights, "light", where + "/extensions/KHR_lights_punctual/light",
                        context);
}

Node read_node(const tinygltf::Model& model, std::size_t i, const Asset& asset, const LoadContext& context) {
  const tinygltf::Node& source = model.nodes[i];
  const std::string where = pointer("nodes", i);
  Node node;
  node.name = source.name;
  const std::vector<double> t =
      numbers(source.translation, 3, max_transform_magnitude, where + "/translation", context);
  if (!t.empty()) node.translation = {t[0], t[1], t[2]};
  const std::vector<double> r = numbers(source.rotation, 4, 2, where + "/rotation", context);
  if (!r.empty()) {
    const glm::dquat q = anim::quaternion_xyzw(r[0], r[1], r[2], r[3]);
    if (!(glm::length(q) > 1e-6)) context.fail(where + "/rotation", "expected a unit quaternion, got one of length 0");
    node.rotation = glm::normalize(q);
  }
  const std::vector<double> s = numbers(source.scale, 3, max_transform_magnitude, where + "/scale", context);
  if (!s.empty()) node.scale = {s[0], s[1], s[2]};
  const std::vector<double> m = numbers(source.matrix, 16, max_transform_magnitude, where + "/matrix", context);
  if (!m.empty()) {
    glm::dmat4 matrix;
    for (int c = 0; c < 4; ++c)
      for (int row = 0; row < 4; ++row) matrix[c][row] = m[static_cast<std::size_t>(4 * c + row)];  // column-major
    node.matrix = matrix;
  }
  node.mesh = optional_index(source.mesh, model.meshes.size(), "mesh", where + "/mesh", context);
  node.skin = optional_index(source.skin, model.skins.size(), "skin", where + "/skin", context);
  node.camera = optional_index(source.camera, model.cameras.size(), "camera", where + "/camera", context);
  node.light = node_light(source, model.lights.size(), where, context);
  node.weights = numbers(source.weights, source.weights.size(), 1e9, where + "/weights", context);
  if (!node.weights.empty()) {
    const Mesh* mesh = node.mesh ? asset.meshes[*node.mesh].get() : nullptr;
    const std::size_t targets = mesh != nullptr ? mesh->targets.size() : node.weights.size();
    if (node.weights.size() != targets) {
      context.fail(where + "/weights", fmt::format("{} weights for the {} morph targets of mesh {}",
                                                   node.weights.size(), targets, *node.mesh));
    }
  }
  for (std::size_t k = 0; k < source.children.size(); ++k) {
    node.children.push_back(*optional_index(source.children[k] < 0 ? -2 : source.children[k], model.nodes.size(),
                                            "node", fmt::format("{}/children/{}", where, k), context));
  }
  return node;
}

void link_parents(Asset& asset, const LoadContext& context) {
  for (std::size_t i = 0; i < asset.nodes.size(); ++i) {
    for (std::size_t k = 0; k < asset.nodes[i].children.size(); ++k) {
      const std::size_t child = asset.nodes[i].children[k];
      const std::string where = fmt::format("/nodes/{}/children/{}", i, k);
      if (child == i) context.fail(where, "a node cannot be its own child");
      if (const auto parent = asset.nodes[child].parent) {
        context.fail(where,
                     fmt::format("node {} is already a child of node {} (a node has one parent)", child, *parent));
      }
      asset.nodes[child].parent = i;
    }
  }
  for (std::size_t i = 0; i < asset.nodes.size(); ++i) {
    int depth = 0;
    for (auto p = asset.nodes[i].parent; p; p = asset.nodes[*p].parent) {
      if (*p == i) context.fail(pointer("nodes", i), "its chain of parents comes back to it (a cycle)");
      if (++depth > max_node_depth) {
        context.fail(pointer("nodes", i), fmt::format("its chain of parents is deeper than {} levels", max_node_depth));
      }
    }
  }
}

void choose_scene(const tinygltf::Model& model, Asset& asset, const LoadContext& context) {
  if (model.scenes.empty()) {
    if (model.defaultScene >= 0) {
      context.fail("/scene", fmt::format("scene {} does not exist (the file has no scenes)", model.defaultScene));
    }
    for (std::size_t i = 0; i < asset.nodes.size(); ++i)
      if (!asset.nodes[i].parent) asset.scene_nodes.push_back(i);
    return;
  }
  const std::size_t scene =
      *optional_index(model.defaultScene < 0 ? 0 : model.defaultScene, model.scenes.size(), "scene", "/scene", context);
  std::set<std::size_t> seen;
  const std::vector<int>& roots = model.scenes[scene].nodes;
  for (std::size_t k = 0; k < roots.size(); ++k) {
    const std::string where = fmt::format("/scenes/{}/nodes/{}", scene, k);
    const std::size_t node = *optional_index(roots[k] < 0 ? -2 : roots[k], asset.nodes.size(), "node", where, context);
    if (const auto parent = asset.nodes[node].parent) {
      context.fail(where, fmt::format("node {} is not a root node: it is a child of node {}", node, *parent));
    }
    if (!seen.insert(node).second) context.fail(where, fmt::format("node {} is listed twice", node));
    asset.scene_nodes.push_back(node);
  }
}

Skin read_skin(const tinygltf::Model& model, std::size_t i, const AccessorReader& accessors,
               const LoadContext& context) {
  const tinygltf::Skin& source = model.skins[i];
  const std::string where = pointer("skins", i);
  Skin skin;
  skin.name = source.name;
  if (source.joints.empty()) context.fail(where + "/joints", "expected at least one joint");
  for (std::size_t k = 0; k < source.joints.size(); ++k) {
    skin.joints.push_back(*optional_index(source.joints[k] < 0 ? -2 : source.joints[k], model.nodes.size(), "node",
                                          fmt::format("{}/joints/{}", where, k), context));
  }
  skin.inverse_bind_matrices.assign(skin.joints.size(), glm::dmat4(1.0));
  if (source.inverseBindMatrices >= 0) {
    const std::string at = where + "/inverseBindMatrices";
    const std::vector<double> m = accessors.numbers(source.inverseBindMatrices, at, TINYGLTF_TYPE_MAT4, {float32});
    if (m.size() / 16 < skin.joints.size()) {
      context.fail(at, fmt::format("accessor {} has {} matrices for {} joints", source.inverseBindMatrices,
                                   m.size() / 16, skin.joints.size()));
    }
    for (std::size_t j = 0; j < skin.joints.size(); ++j)
      for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row)
          skin.inverse_bind_matrices[j][c][row] = m[16 * j + static_cast<std::size_t>(4 * c + row)];
  } else if (source.inverseBindMatrices != -1) {
    context.fail(where + "/inverseBindMatrices", "expected an accessor index");
  }
  return skin;
}

void check_skinned_nodes(const Asset& asset, const LoadContext& context) {
  for (std::size_t i = 0; i < asset.nodes.size(); ++i) {
    const Node& node = asset.nodes[i];
    if (!node.skin) continue;
    const std::string where = pointer("nodes", i);
    if (!node.mesh) context.fail(where + "/skin", "a skin without a mesh");
    const Mesh* mesh = asset.meshes[*node.mesh].get();
    if (mesh == nullptr) continue;  // nothing drawn
    if (mesh->skin.influences == 0) {
      context.fail(where + "/skin", fmt::format("mesh {} has no JOINTS_0 and WEIGHTS_0 to skin", *node.mesh));
    }
    const std::size_t joints = asset.skins[*node.skin].joints.size();
    for (std::size_t k = 0; k < mesh->skin.joints.size(); ++k) {
      if (mesh->skin.weights[k] != 0.0f && mesh->skin.joints[k] >= joints) {
        context.fail(where + "/skin", fmt::format("mesh {} weights joint {}, but skin {} has {} joints", *node.mesh,
                                                  mesh->skin.joints[k], *node.skin, joints));
      }
    }
  }
}

Camera read_camera(const tinygltf::Camera& source, const std::string& where, const LoadContext& context) {
  Camera camera;
  camera.name = source.name;
  const auto positive = [&](double x, const std::string& at) {
    if (!(x > 0) || !std::isfinite(x)) context.fail(at, fmt::format("expected a positive number, got {}", x));
    return x;
  };
  const auto non_negative = [&](double x, const std::string& at) {
    if (!(x >= 0) || !std::isfinite(x)) context.fail(at, fmt::format("expected a number ≥ 0, got {}", x));
    return x;
  };
  if (source.type == "perspective") {
    const double yfov = positive(source.perspective.yfov, where + "/perspective/yfov");
    if (!(yfov < std::numbers::pi)) {
      context.fail(where + "/perspective/yfov", fmt::format("expected less than π radians, got {}", yfov));
    }
    camera.yfov_degrees = yfov * 180 / std::numbers::pi;
    if (source.perspective.aspectRatio != 0) {
      camera.aspect_ratio = positive(source.perspective.aspectRatio, where + "/perspective/aspectRatio");
    }
    camera.znear = non_negative(source.perspective.znear, where + "/perspective/znear");
  } else if (source.type == "orthographic") {
    camera.projection = world::CameraPose::Projection::orthographic;
    camera.xmag = positive(std::abs(source.orthographic.xmag), where + "/orthographic/xmag");
    camera.ymag = positive(std::abs(source.orthographic.ymag), where + "/orthographic/ymag");
    camera.znear = non_negative(source.orthographic.znear, where + "/orthographic/znear");
  } else {
    context.fail(where + "/type",
                 fmt::format("unknown camera type \"{}\" (expected perspective or orthographic)", source.type));
  }
  return camera;
}

Light read_light(const tinygltf::Light& source, const std::string& where, const LoadContext& context) {
  Light result;
  result.name = source.name;
  world::Light& light = result.light;
  if (source.type == "directional") {
    light.type = world::Light::Type::directional;
  } else if (source.type == "point") {
    light.type = world::Light::Type::point;
  } else if (source.type == "spot") {
    light.type = world::Light::Type::spot;
    const double inner = source.spot.innerConeAngle, outer = source.spot.outerConeAngle;
    if (!(inner >= 0 && inner < outer && outer <= std::numbers::pi / 2)) {
      context.fail(where + "/spot",
                   fmt::format("expected 0 ≤ innerConeAngle < outerConeAngle ≤ π/2, got {} and {}", inner, outer));
    }
    light.inner_cone_degrees = inner * 180 / std::numbers::pi;
    light.outer_cone_degrees = outer * 180 / std::numbers::pi;
  } else {
    context.fail(where + "/type",
                 fmt::format("unknown light type \"{}\" (expected directional, point or spot)", source.type));
  }
  const std::vector<double> color = numbers(source.color, 3, 1e9, where + "/color", context);
  if (!color.empty()) light.color = {color[0], color[1], color[2]};
  if (!(light.color.r >= 0 && light.color.g >= 0 && light.color.b >= 0)) {
    context.fail(where + "/color", "expected components ≥ 0");
  }
  if (!(source.intensity >= 0) || !std::isfinite(source.intensity)) {
    context.fail(where + "/intensity", fmt::format("expected a number ≥ 0, got {}", source.intensity));
  }
  // Candela (point, spot) or lux (directional) to pace's radiance scale: a white Lambert surface
  // facing the light reflects E / π (docs/gltf.md, "Units").
  light.intensity = source.intensity / std::numbers::pi;
  if (!(source.range >= 0) || !std::isfinite(source.range)) {
    context.fail(where + "/range", fmt::format("expected a positive number, got {}", source.range));
  }
  light.range = light.type == world::Light::Type::directional ? 0 : source.range;
  return result;
}

}  // namespace

std::vector<std::string> object_names(const std::vector<std::string>& node_names) {
  std::map<std::string, int> uses;
  for (const std::string& name : node_names) ++uses[name];
  std::vector<std::string> names(node_names.size());
  for (std::size_t i = 0; i < node_names.size(); ++i) {
    const bool unique = !node_names[i].empty() && uses[node_names[i]] == 1;
    names[i] = unique ? node_names[i] : fmt::format("{}#{}", node_names[i], i);
  }
  // A node literally named "arm#1" beside a second "arm" (index 1): the literal one gives way.
  std::map<std::string, int> taken;
  for (const std::string& name : names) ++taken[name];
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (taken[names[i]] > 1 && names[i] == node_names[i]) names[i] = fmt::format("{}#{}", node_names[i], i);
  }
  return names;
}

void build_scene_graph(const Document& document, const AccessorReader& accessors, Asset& asset,
                       const LoadContext& context) {
  const tinygltf::Model& model = document.model;
  for (std::size_t i = 0; i < model.nodes.size(); ++i) asset.nodes.push_back(read_node(model, i, asset, context));
  std::vector<std::string> names;
  for (const Node& node : asset.nodes) names.push_back(node.name);
  const std::vector<std::string> unique = object_names(names);
  for (std::size_t i = 0; i < asset.nodes.size(); ++i) asset.nodes[i].object_name = unique[i];
  link_parents(asset, context);
  choose_scene(model, asset, context);
  for (std::size_t i = 0; i < model.skins.size(); ++i) asset.skins.push_back(read_skin(model, i, accessors, context));
  check_skinned_nodes(asset, context);
  for (std::size_t i = 0; i < model.cameras.size(); ++i)
    asset.cameras.push_back(read_camera(model.cameras[i], pointer("cameras", i), context));
  for (std::size_t i = 0; i < model.lights.size(); ++i) {
    asset.lights.push_back(
        read_light(model.lights[i], "/extensions/KHR_lights_punctual/lights/" + std::to_string(i), context));
  }
}

}  // namespace pace::gltf
