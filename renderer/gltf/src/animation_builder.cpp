#include "animation_builder.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/core.h>

namespace pace::gltf {
namespace {

// Key times in frames and the output values, `components` per key and per slot (CUBICSPLINE keys
// have three slots: in-tangent, value, out-tangent).
struct SamplerData {
  anim::Interpolation interpolation = anim::Interpolation::linear;
  std::vector<double> frames;
  std::vector<double> output;
  std::size_t components = 0;
  std::string output_at;  // the output accessor's pointer

  int slots() const noexcept { return interpolation == anim::Interpolation::hermite ? 3 : 1; }
  // Key k's slot (0 in-tangent, 1 value, 2 out-tangent for cubic; 0 value otherwise), component c.
  double at(std::size_t k, int slot, std::size_t c) const noexcept {
    return output[(k * static_cast<std::size_t>(slots()) + static_cast<std::size_t>(slot)) * components + c];
  }
  double value(std::size_t k, std::size_t c) const noexcept { return at(k, slots() == 3 ? 1 : 0, c); }
};

SamplerData read_sampler(const tinygltf::Animation& animation, int index, const std::string& animation_at,
                         TargetPath path, std::size_t components, const AccessorReader& accessors, double fps,
                         const LoadContext& context) {
  const std::string where = fmt::format("{}/samplers/{}", animation_at, index);
  const tinygltf::AnimationSampler& sampler = animation.samplers[static_cast<std::size_t>(index)];
  SamplerData data;
  data.components = components;
  if (sampler.interpolation == "STEP") {
    data.interpolation = anim::Interpolation::step;
  } else if (sampler.interpolation == "CUBICSPLINE") {
    data.interpolation = anim::Interpolation::hermite;
  } else if (sampler.interpolation != "LINEAR") {
    context.fail(where + "/interpolation",
                 fmt::format("unknown value \"{}\" (expected LINEAR, STEP or CUBICSPLINE)", sampler.interpolation));
  }
  const std::string input_at = where + "/input";
  const std::vector<double> seconds = accessors.numbers(sampler.input, input_at, TINYGLTF_TYPE_SCALAR, {float32});
  for (std::size_t k = 1; k < seconds.size(); ++k) {
    if (!(seconds[k] > seconds[k - 1])) {
      context.fail(pointer("accessors", static_cast<std::size_t>(sampler.input)),
                   fmt::format("key {} at {} s is not after key {} at {} s: key times must increase (used at {})", k,
                               seconds[k], k - 1, seconds[k - 1], input_at));
    }
  }
  for (const double t : seconds) data.frames.push_back(t * fps);
  data.output_at = where + "/output";
  const int type = path == TargetPath::weights    ? TINYGLTF_TYPE_SCALAR
                   : path == TargetPath::rotation ? TINYGLTF_TYPE_VEC4
                                                  : TINYGLTF_TYPE_VEC3;
  data.output =
      path == TargetPath::translation || path == TargetPath::scale
          ? accessors.numbers(sampler.output, data.output_at, type, {float32})
          : accessors.numbers(sampler.output, data.output_at, type, {float32, snorm8, unorm8, snorm16, unorm16});
  const std::size_t expected = seconds.size() * static_cast<std::size_t>(data.slots()) * components;
  if (data.output.size() != expected) {
    context.fail(data.output_at, fmt::format("accessor {} holds {} numbers; {} keys{} of {} need {}", sampler.output,
                                             data.output.size(), seconds.size(),
                                             data.slots() == 3 ? " (tangents, value, tangents)" : "",
                                             path == TargetPath::weights  ? fmt::format("{} weights", components)
                                             : type == TINYGLTF_TYPE_VEC4 ? "VEC4"
                                                                          : "VEC3",
                                             expected));
  }
  return data;
}

anim::Curve component_curve(const SamplerData& data, std::size_t c, double fps) {
  std::vector<anim::Knot> knots(data.frames.size());
  for (std::size_t k = 0; k < knots.size(); ++k) {
    anim::Knot& knot = knots[k];
    knot.time = data.frames[k];
    knot.value = data.value(k, c);
    knot.rule = anim::SlopeRule::user;
    knot.interpolation = data.interpolation;
    if (data.interpolation == anim::Interpolation::hermite) {
      // glTF tangents are per second; anim's slopes per frame.
      knot.in_slope = data.at(k, 0, c) / fps;
      knot.out_slope = data.at(k, 2, c) / fps;
      knot.broken = knot.in_slope != knot.out_slope;
    }
  }
  return anim::Curve(std::move(knots));
}

anim::QuaternionCurve rotation_curve(const SamplerData& data, double fps) {
  const auto quaternion = [&](std::size_t k, int slot, double scale) {
    return anim::quaternion_xyzw(data.at(k, slot, 0) * scale, data.at(k, slot, 1) * scale, data.at(k, slot, 2) * scale,
                                 data.at(k, slot, 3) * scale);
  };
  std::vector<anim::QuaternionKey> keys(data.frames.size());
  for (std::size_t k = 0; k < keys.size(); ++k) {
    keys[k].time = data.frames[k];
    if (data.interpolation == anim::Interpolation::hermite) {
      keys[k].in_tangent = quaternion(k, 0, 1 / fps);
      keys[k].value = quaternion(k, 1, 1);
      keys[k].out_tangent = quaternion(k, 2, 1 / fps);
    } else {
      keys[k].value = quaternion(k, 0, 1);
    }
  }
  return anim::QuaternionCurve(std::move(keys), data.interpolation);
}

std::optional<TargetPath> path_of(const std::string& name) {
  if (name == "translation") return TargetPath::translation;
  if (name == "rotation") return TargetPath::rotation;
  if (name == "scale") return TargetPath::scale;
  if (name == "weights") return TargetPath::weights;
  return std::nullopt;
}

}  // namespace

std::vector<Animation> build_animations(const Document& document, const AccessorReader& accessors, const Asset& asset,
                                        const LoadContext& context) {
  std::vector<Animation> animations;
  const double fps = context.options.fps;
  for (std::size_t a = 0; a < document.model.animations.size(); ++a) {
    const tinygltf::Animation& source = document.model.animations[a];
    const std::string animation_at = pointer("animations", a);
    Animation animation;
    animation.name = source.name;
    for (std::size_t c = 0; c < source.channels.size(); ++c) {
      const tinygltf::AnimationChannel& channel_source = source.channels[c];
      const std::string where = fmt::format("{}/channels/{}", animation_at, c);
      const std::optional<TargetPath> path = path_of(channel_source.target_path);
      if (!path) {
        context.warn(fmt::format("{}: target path \"{}\" is not animated by pace", where, channel_source.target_path));
        continue;
      }
      if (channel_source.target_node == -1) {
        context.warn(fmt::format("{}: a channel without a target node is ignored", where));
        continue;
      }
      if (channel_source.target_node < 0 ||
          static_cast<std::size_t>(channel_source.target_node) >= asset.nodes.size()) {
        context.fail(where + "/target/node", fmt::format("node {} does not exist (there are {})",
                                                         channel_source.target_node, asset.nodes.size()));
      }
      if (channel_source.sampler < 0 || static_cast<std::size_t>(channel_source.sampler) >= source.samplers.size()) {
        context.fail(where + "/sampler", fmt::format("sampler {} does not exist (there are {})", channel_source.sampler,
                                                     source.samplers.size()));
      }
      Channel channel;
      channel.node = static_cast<std::size_t>(channel_source.target_node);
      channel.path = *path;
      channel.pointer = where;
      const Node& node = asset.nodes[channel.node];
      if (node.matrix) {
        context.fail(where + "/target/node", fmt::format("node {} has a matrix; an animated node must use translation, "
                                                         "rotation and scale",
                                                         channel.node));
      }
      std::size_t components = *path == TargetPath::rotation ? 4 : 3;
      if (*path == TargetPath::weights) {
        const Mesh* mesh = node.mesh ? asset.meshes[*node.mesh].get() : nullptr;
        if (node.mesh && mesh == nullptr) continue;  // a mesh with nothing to draw
        if (mesh == nullptr || mesh->targets.empty()) {
          context.fail(where + "/target", fmt::format("animates the morph weights of node {}, whose mesh has no morph "
                                                      "targets",
                                                      channel.node));
        }
        components = mesh->targets.size();
      }
      const SamplerData data =
          read_sampler(source, channel_source.sampler, animation_at, *path, components, accessors, fps, context);
      try {
        if (*path == TargetPath::rotation) {
          channel.rotation = rotation_curve(data, fps);
        } else if (*path == TargetPath::weights) {
          for (std::size_t t = 0; t < components; ++t) channel.weights.emplace_back(component_curve(data, t, fps));
        } else {
          channel.vector = anim::Vec3Channel(anim::ScalarChannel(component_curve(data, 0, fps)),
                                             anim::ScalarChannel(component_curve(data, 1, fps)),
                                             anim::ScalarChannel(component_curve(data, 2, fps)));
        }
      } catch (const std::invalid_argument& e) {
        context.fail(data.output_at, e.what());
      }
      channel.start_frame = data.frames.front();
      channel.end_frame = data.frames.back();
      animation.start_frame =
          animation.channels.empty() ? channel.start_frame : std::min(animation.start_frame, channel.start_frame);
      animation.end_frame =
          animation.channels.empty() ? channel.end_frame : std::max(animation.end_frame, channel.end_frame);
      animation.channels.push_back(std::move(channel));
    }
    animations.push_back(std::move(animation));
  }
  return animations;
}

}  // namespace pace::gltf
