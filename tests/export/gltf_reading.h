#pragma once
// The export tests' own reading of a glTF file: tinygltf's parser for the JSON and buffers, then
// every number the tests compare computed here by hand, from the glTF 2.0 specification — the
// CUBICSPLINE Hermite (§ Appendix C), STEP holds, node TRS composition and the hierarchy — and not
// by the writer's code.

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace pace::test {

inline tinygltf::Model read_gltf(const std::vector<unsigned char>& bytes) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  const bool ok =
      binary ? loader.LoadBinaryFromMemory(&model, &error, &warning, bytes.data(), static_cast<unsigned>(bytes.size()))
             : loader.LoadASCIIFromString(&model, &error, &warning, reinterpret_cast<const char*>(bytes.data()),
                                          static_cast<unsigned>(bytes.size()), "");
  if (!ok) throw std::runtime_error("tinygltf could not read the export: " + error);
  return model;
}

// An accessor's floats, `width` per element, honouring byteStride.
inline std::vector<double> accessor_floats(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& accessor = model.accessors.at(static_cast<std::size_t>(index));
  if (accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) throw std::runtime_error("expected float data");
  const int width = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
  const tinygltf::BufferView& view = model.bufferViews.at(static_cast<std::size_t>(accessor.bufferView));
  const auto& data = model.buffers.at(static_cast<std::size_t>(view.buffer)).data;
  const std::size_t stride = view.byteStride ? view.byteStride : sizeof(float) * static_cast<std::size_t>(width);
  std::vector<double> out;
  for (std::size_t i = 0; i < accessor.count; ++i) {
    for (int c = 0; c < width; ++c) {
      float value;
      std::memcpy(&value, &data.at(view.byteOffset + accessor.byteOffset + i * stride + sizeof(float) * c),
                  sizeof(float));
      out.push_back(value);
    }
  }
  return out;
}

inline std::vector<std::uint32_t> accessor_indices(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& accessor = model.accessors.at(static_cast<std::size_t>(index));
  const tinygltf::BufferView& view = model.bufferViews.at(static_cast<std::size_t>(accessor.bufferView));
  const auto& data = model.buffers.at(static_cast<std::size_t>(view.buffer)).data;
  std::vector<std::uint32_t> out(accessor.count);
  if (accessor.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) throw std::runtime_error("expected uint32");
  std::memcpy(out.data(), &data.at(view.byteOffset + accessor.byteOffset), 4 * accessor.count);
  return out;
}

// Whether `stored` (a 32-bit float's value) is the largest float at or below `exact` seconds: it is
// a float, not above `exact`, and the next float up is above it.
inline bool float_at_or_below(double stored, double exact) {
  const auto f = static_cast<float>(stored);
  if (static_cast<double>(f) != stored) return false;  // not a float at all
  const double above = std::nextafter(f, std::numeric_limits<float>::infinity());
  return stored <= exact && above > exact;
}

// One animation channel's keys.
struct ChannelKeys {
  std::string path;           // translation, rotation, scale
  std::string interpolation;  // STEP, LINEAR, CUBICSPLINE
  int width = 3;
  std::vector<double> times;  // seconds
  std::vector<glm::dvec4> in, value, out;
};

inline ChannelKeys channel_keys(const tinygltf::Model& model, const tinygltf::Animation& animation,
                                const tinygltf::AnimationChannel& channel) {
  const tinygltf::AnimationSampler& sampler = animation.samplers.at(static_cast<std::size_t>(channel.sampler));
  ChannelKeys keys;
  keys.path = channel.target_path;
  keys.interpolation = sampler.interpolation;
  keys.width = keys.path == "rotation" ? 4 : 3;
  keys.times = accessor_floats(model, sampler.input);
  const std::vector<double> data = accessor_floats(model, sampler.output);
  const auto element = [&](std::size_t e) {
    glm::dvec4 v(0.0);
    for (int c = 0; c < keys.width; ++c) v[c] = data.at(e * static_cast<std::size_t>(keys.width) + c);
    return v;
  };
  for (std::size_t k = 0; k < keys.times.size(); ++k) {
    if (keys.interpolation == "CUBICSPLINE") {
      keys.in.push_back(element(3 * k));
      keys.value.push_back(element(3 * k + 1));
      keys.out.push_back(element(3 * k + 2));
    } else {
      keys.value.push_back(element(k));
    }
  }
  return keys;
}

// The channel at `seconds`, as the glTF 2.0 specification defines it: clamped outside the keys;
// STEP holds key k until t_{k+1}; CUBICSPLINE is, with s = (t − t_k) / Δ, Δ = t_{k+1} − t_k,
//   p = (2s³ − 3s² + 1) v_k + Δ (s³ − 2s² + s) b_k + (−2s³ + 3s²) v_{k+1} + Δ (s³ − s²) a_{k+1}
// (b_k key k's out-tangent, a_{k+1} key k+1's in-tangent); rotations normalised afterwards.
inline glm::dvec4 sample_channel(const ChannelKeys& keys, double seconds) {
  const std::size_t n = keys.times.size();
  glm::dvec4 v;
  if (seconds <= keys.times.front()) {
    v = keys.value.front();
  } else if (seconds >= keys.times.back()) {
    v = keys.value.back();
  } else {
    std::size_t k = 0;
    while (k + 2 < n && keys.times[k + 1] <= seconds) ++k;
    const double delta = keys.times[k + 1] - keys.times[k];
    const double s = (seconds - keys.times[k]) / delta;
    if (keys.interpolation == "STEP") {
      v = keys.value[k];
    } else if (keys.interpolation == "LINEAR") {
      v = keys.value[k] * (1.0 - s) + keys.value[k + 1] * s;
    } else {
      const double s2 = s * s, s3 = s2 * s;
      v = (2 * s3 - 3 * s2 + 1) * keys.value[k] + delta * (s3 - 2 * s2 + s) * keys.out[k] +
          (-2 * s3 + 3 * s2) * keys.value[k + 1] + delta * (s3 - s2) * keys.in[k + 1];
    }
  }
  if (keys.width == 4) v /= glm::length(v);
  return v;
}

inline glm::dquat as_quaternion(glm::dvec4 xyzw) { return glm::dquat(xyzw.w, xyzw.x, xyzw.y, xyzw.z); }

// Node TRS at `seconds`: the node's own values, replaced by its animated channels.
struct NodeTrs {
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
  glm::dvec3 scale{1.0};
};

inline NodeTrs node_trs(const tinygltf::Model& model, int node_index, double seconds) {
  const tinygltf::Node& node = model.nodes.at(static_cast<std::size_t>(node_index));
  NodeTrs trs;
  if (node.translation.size() == 3) trs.translation = {node.translation[0], node.translation[1], node.translation[2]};
  if (node.rotation.size() == 4)
    trs.rotation = glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
  if (node.scale.size() == 3) trs.scale = {node.scale[0], node.scale[1], node.scale[2]};
  for (const tinygltf::Animation& animation : model.animations) {
    for (const tinygltf::AnimationChannel& channel : animation.channels) {
      if (channel.target_node != node_index) continue;
      const glm::dvec4 v = sample_channel(channel_keys(model, animation, channel), seconds);
      if (channel.target_path == "translation") trs.translation = glm::dvec3(v);
      if (channel.target_path == "rotation") trs.rotation = as_quaternion(v);
      if (channel.target_path == "scale") trs.scale = glm::dvec3(v);
    }
  }
  return trs;
}

// T · R · S, written out: columns R·e_i·s_i, then the translation.
inline glm::dmat4 trs_matrix(const NodeTrs& trs) {
  const glm::dmat3 r = glm::mat3_cast(trs.rotation);
  glm::dmat4 m(1.0);
  for (int c = 0; c < 3; ++c) m[c] = glm::dvec4(r[c] * trs.scale[c], 0.0);
  m[3] = glm::dvec4(trs.translation, 1.0);
  return m;
}

// The node's world matrix at `seconds`: its ancestors' matrices, root first.
inline glm::dmat4 node_world(const tinygltf::Model& model, int node_index, double seconds) {
  std::map<int, int> parent;
  for (std::size_t i = 0; i < model.nodes.size(); ++i)
    for (const int child : model.nodes[i].children) parent[child] = static_cast<int>(i);
  glm::dmat4 world = trs_matrix(node_trs(model, node_index, seconds));
  for (auto up = parent.find(node_index); up != parent.end(); up = parent.find(up->second))
    world = trs_matrix(node_trs(model, up->second, seconds)) * world;
  return world;
}

inline int node_named(const tinygltf::Model& model, const std::string& name) {
  for (std::size_t i = 0; i < model.nodes.size(); ++i)
    if (model.nodes[i].name == name) return static_cast<int>(i);
  throw std::runtime_error("no node named " + name);
}

// The node that carries the mesh called `name`.
inline int mesh_node(const tinygltf::Model& model, const std::string& name) {
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const int mesh = model.nodes[i].mesh;
    if (mesh >= 0 && model.meshes[static_cast<std::size_t>(mesh)].name == name) return static_cast<int>(i);
  }
  throw std::runtime_error("no mesh node for " + name);
}

}  // namespace pace::test
