#include "pace/export/gltf_retime.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include <fmt/core.h>
#include <glm/geometric.hpp>

#include "gltf_buffer.h"
#include "key_sampler.h"
#include "pace/base/closest_match.h"
#include "pace/base/input_error.h"
#include "pace/export/retime_keys.h"
#include "pace/export/retime_timing.h"
#include "pace/gltf/gltf_model.h"
#include "pace/gltf/image_format.h"
#include "pace/scene/asset_scene.h"
#include "pace/scene/scene_limits.h"
#include "world_origin.h"

namespace pace::exporter {
namespace {

using gltf::AssetError;

// A trajectory shorter than this fraction of its distance from the origin (or of one unit) is
// rounding noise in keys that hold still, not motion to retime.
constexpr double min_travel = 1e-6;

// A played channel of the retimed nodes and where it sits in the file.
struct RetimedChannel {
  const gltf::Channel* channel = nullptr;
  std::size_t animation = 0, index = 0;  // /animations/a/channels/c
};

std::pair<std::size_t, std::size_t> channel_place(const gltf::Channel& channel) {
  std::size_t a = 0, c = 0;
  if (std::sscanf(channel.pointer.c_str(), "/animations/%zu/channels/%zu", &a, &c) != 2)
    throw std::logic_error("retime: a channel without its place in the file: " + channel.pointer);
  return {a, c};
}

std::size_t find_node(const gltf::Asset& asset, const std::string& name) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < asset.nodes.size(); ++i) {
    if (asset.nodes[i].object_name == name) return i;
    names.push_back(asset.nodes[i].object_name);
  }
  const auto suggestion = base::closest_match(name, names);
  throw AssetError(asset.file, "--node",
                   fmt::format("no node named \"{}\"{}", name,
                               suggestion            ? fmt::format(" (did you mean \"{}\"?)", *suggestion)
                               : asset.nodes.empty() ? std::string(" (the asset has no nodes)")
                                                     : std::string()));
}

// How closely a player's cubic between keys must follow c(w(t)) before pace retime adds keys: 1e-5
// of the channel's own range of values (translation, weights; for a node's path, at most 1e-5 of
// its length through a uniformly scaled parent — a tenth of what the three.js check allows), 1e-5
// of a scale's size, 2e-5 on a unit quaternion's components (about 4e-5 rad).
constexpr double relative_key_tolerance = 1e-5;
constexpr double rotation_key_tolerance = 2e-5;

KeyRefinement refinement_for(const gltf::Channel& channel, const ChannelFunction& function,
                             std::span<const double> key_times, double fps) {
  KeyRefinement refinement;
  refinement.fps = fps;
  if (function.path == KeyedPath::rotation) {
    refinement.tolerance = rotation_key_tolerance;
    return refinement;
  }
  const auto width = static_cast<std::size_t>(function.width);
  std::vector<double> value(width), rate(width), low(width, HUGE_VAL), high(width, -HUGE_VAL);
  for (const double tau : key_times) {
    function.sample(tau, anim::Side::right, value, rate);
    for (std::size_t c = 0; c < width; ++c) {
      low[c] = std::min(low[c], value[c]);
      high[c] = std::max(high[c], value[c]);
    }
  }
  double size = 0;
  for (std::size_t c = 0; c < width; ++c) {
    const double span = high[c] - low[c];
    const double magnitude = std::max(std::abs(low[c]), std::abs(high[c]));
    size = std::max(size, channel.path == gltf::TargetPath::scale ? magnitude : span);
  }
  if (channel.path == gltf::TargetPath::weights) size = std::max(size, 1.0);
  refinement.tolerance = relative_key_tolerance * size;
  return refinement;
}

ChannelFunction channel_function(const gltf::Channel& channel) {
  ChannelFunction function;
  if (channel.rotation) {
    function.path = KeyedPath::rotation;
    function.width = 4;
    const anim::QuaternionCurve* curve = &*channel.rotation;
    function.sample = [curve](double tau, anim::Side side, std::span<double> value, std::span<double> rate) {
      const anim::QuaternionSample s = curve->sample(tau, side);
      const double v[] = {s.rotation.x, s.rotation.y, s.rotation.z, s.rotation.w};
      const double r[] = {s.rate.x, s.rate.y, s.rate.z, s.rate.w};
      std::copy(v, v + 4, value.begin());
      std::copy(r, r + 4, rate.begin());
    };
  } else if (channel.vector) {
    function.path = channel.path == gltf::TargetPath::scale ? KeyedPath::scale : KeyedPath::translation;
    const anim::Vec3Channel* vector = &*channel.vector;
    function.sample = [vector](double tau, anim::Side side, std::span<double> value, std::span<double> rate) {
      const anim::Vec3Sample s = vector->evaluate(tau, side);
      for (int c = 0; c < 3; ++c) {
        value[static_cast<std::size_t>(c)] = s.value[c];
        rate[static_cast<std::size_t>(c)] = s.slope[c];
      }
    };
  } else {
    function.path = KeyedPath::weights;
    function.width = static_cast<int>(channel.weights.size());
    const std::vector<anim::ScalarChannel>* weights = &channel.weights;
    function.sample = [weights](double tau, anim::Side side, std::span<double> value, std::span<double> rate) {
      for (std::size_t c = 0; c < weights->size(); ++c) {
        const anim::CurveSample s = (*weights)[c].evaluate(tau, side);
        value[c] = s.value;
        rate[c] = s.slope;
      }
    };
  }
  return function;
}

class Retimer {
 public:
  Retimer(const RetimeRequest& request, gltf::EditableAsset& editable, RetimeResult& result)
      : request_(request), result_(result), editable_(editable), asset_(editable.asset), model_(editable.model) {}

  std::vector<unsigned char> run(GltfContainer container) {
    node_ = find_node(asset_, request_.node);
    result_.node = node_;
    result_.node_name = asset_.nodes[node_].object_name;
    select_channels();
    choose_frames();
    const RetimeWarp warp = measure();
    merge_buffers();
    GltfBuffer buffer(model_);
    embed_images(buffer);
    for (const RetimedChannel& retimed : channels_) key_channel(retimed, warp, buffer);
    buffer.finish();

    return serialise_model(model_, container == GltfContainer::binary);
  }

 private:
  [[noreturn]] void fail(const std::string& place, const std::string& what) const {
    throw AssetError(asset_.file, place, what);
  }
  std::string node_place() const { return fmt::format("/nodes/{}", node_); }

  bool animation_scope() const noexcept { return request_.scope == RetimeScope::animation; }

  // Unspecified scope under a moving ancestor, where the node's own channels cannot change its
  // world speed: refused, pointing to the scope that can.
  [[noreturn]] void refuse_node_scope(const std::string& why) const {
    fail(node_place(),
         fmt::format("retiming node \"{}\" alone cannot change its world speed: {}, and its world motion comes "
                     "from its animated ancestor \"{}\"; {}",
                     result_.node_name, why, asset_.nodes[*animated_ancestor_].object_name, animation_scope_hint));
  }

  void select_channels() {
    std::vector<std::size_t> animations;
    try {
      animations = scene::played_animations(asset_, request_.animation);
    } catch (const std::invalid_argument& e) {
      fail("--animation", e.what());
    }
    std::set<std::size_t> targets{node_};
    if (request_.with_children) {
      std::vector<std::size_t> stack{node_};
      while (!stack.empty()) {
        const std::size_t n = stack.back();
        stack.pop_back();
        for (const std::size_t child : asset_.nodes[n].children) {
          targets.insert(child);
          stack.push_back(child);
        }
      }
    }
    std::set<std::size_t> ancestors;
    for (auto parent = asset_.nodes[node_].parent; parent; parent = asset_.nodes[*parent].parent)
      ancestors.insert(*parent);
    std::set<std::size_t> moving;  // the played animations with a channel on the node or an ancestor
    for (const std::size_t a : animations) {
      for (const gltf::Channel& channel : asset_.animations[a].channels) {
        played_.push_back(&channel);
        if (channel.node == node_) {
          own_.push_back(&channel);
          if (channel.path == gltf::TargetPath::translation) translation_ = &channel;  // the later one plays
        }
        // An ancestor's morph weights do not move the node; its translation, rotation and scale do.
        const bool moves_ancestor = ancestors.count(channel.node) && channel.path != gltf::TargetPath::weights;
        if (moves_ancestor && !animated_ancestor_) animated_ancestor_ = channel.node;
        if (channel.node == node_ || moves_ancestor) {
          moving.insert(a);
          chain_.push_back(&channel);
        }
      }
    }
    for (const std::size_t a : animations) {
      for (const gltf::Channel& channel : asset_.animations[a].channels) {
        if (targets.count(channel.node) || (animation_scope() && moving.count(a))) {
          const auto [file_animation, index] = channel_place(channel);
          channels_.push_back({&channel, file_animation, index});
        }
      }
      if (animation_scope() && moving.count(a)) retimed_animations_.push_back(asset_.animations[a].name);
    }
    const bool refusable = request_.scope == RetimeScope::unspecified && animated_ancestor_;
    if (own_.empty() && !(animation_scope() && animated_ancestor_)) {
      if (refusable) refuse_node_scope("no played channel animates it");
      fail(node_place(),
           fmt::format("node \"{}\" is not animated{}{}; nothing to retime", result_.node_name,
                       animation_scope() ? " (nor is any of its ancestors)" : "",
                       request_.animation.empty() ? std::string(" by any animation")
                                                  : fmt::format(" by animation \"{}\"", request_.animation)));
    }
    if (translation_ == nullptr && !animation_scope()) {
      if (refusable) refuse_node_scope("its translation is not animated");
      fail(node_place(), fmt::format("node \"{}\" has no animated translation: its origin does not move{}, so there "
                                     "is no path to retime by distance{}",
                                     result_.node_name, animated_ancestor_ ? " relative to its parent" : "",
                                     animated_ancestor_ ? " (--scope animation retimes its world path)" : ""));
    }
  }

  void choose_frames() {
    // The node's animated range; in animation scope, of every channel that moves it.
    const std::vector<const gltf::Channel*>& ranged = animation_scope() ? chain_ : own_;
    double first = ranged.front()->start_frame, last = ranged.front()->end_frame;
    for (const gltf::Channel* channel : ranged) {
      first = std::min(first, channel->start_frame);
      last = std::max(last, channel->end_frame);
    }
    const int max_frame = scene::scene_limits::max_frame_number;
    const auto check = [&](int frame, const char* which) {
      if (frame < -max_frame || frame > max_frame)
        fail("--frames", fmt::format("{} frame {} is beyond ±{}", which, frame, max_frame));
    };
    const int a = request_.first_frame.value_or(static_cast<int>(std::lround(std::clamp(first, -1e9, 1e9))));
    const int b = request_.last_frame.value_or(static_cast<int>(std::lround(std::clamp(last, -1e9, 1e9))));
    check(a, "first");
    check(b, "last");
    if (!(b > a)) {
      fail(request_.first_frame ? "--frames" : node_place(),
           fmt::format("frames {}-{}: expected a last frame after the first{}", a, b,
                       request_.first_frame ? "" : " (the node's animated range; --frames chooses another)"));
    }
    result_.first_frame = a;
    result_.last_frame = b;
  }

  anim::DistanceTiming timing() const {
    const anim::FrameInterval frames{static_cast<double>(result_.first_frame), static_cast<double>(result_.last_frame)};
    return retime_timing_over(request_.timing, frames);  // its std::invalid_argument: measure()'s --timing error
  }

  // The trajectory: the node's origin in world space (its ancestors' channels composed), or, in node
  // scope under an animated ancestor, in its parent's space (its translation channel alone).
  RetimeWarp measure() {
    const bool parent_space = !animation_scope() && animated_ancestor_;
    result_.scope = animation_scope() ? RetimeScope::animation : RetimeScope::node;
    if (parent_space) {
      result_.moving_ancestor = asset_.nodes[*animated_ancestor_].object_name;
      result_.notes.push_back(
          fmt::format("node \"{}\" is animated too: the warp is computed in the parent's space "
                      "(the path of \"{}\" relative to its parent), not in world space (--scope animation: from "
                      "its world path)",
                      *result_.moving_ancestor, result_.node_name));
    } else if (animation_scope()) {
      std::string names;
      for (const std::string& name : retimed_animations_)
        names += fmt::format("{}\"{}\"", names.empty() ? "" : ", ", name);
      result_.notes.push_back(
          fmt::format("the warp is computed from the world path of \"{}\"; every channel of "
                      "animation(s) {} follows it",
                      result_.node_name, names));
    }
    const auto origin = std::make_shared<const WorldOrigin>(asset_, node_, played_, parent_space);
    const double a = result_.first_frame, b = result_.last_frame;
    anim::Trajectory trajectory;
    trajectory.position = [origin](double tau) { return origin->position(tau); };
    // The limit from inside [A, B] at its ends (beyond a last key the channel holds still); at a
    // break inside, the later side (the table's adaptive nodes close in on a kink there).
    trajectory.velocity = [origin, b](double tau) {
      return origin->velocity(tau, tau >= b ? anim::Side::left : anim::Side::right);
    };
    trajectory.breaks.push_back(a);
    for (const double t : origin->key_times())
      if (t > a && t < b) trajectory.breaks.push_back(t);
    trajectory.breaks.push_back(b);
    trajectory_breaks_ = trajectory.breaks;
    const auto velocity = [origin](double tau, anim::Side side) { return origin->velocity(tau, side); };
    // Float noise in keys that hold still (exporters sample every frame) is no motion either.
    double extent = 1;
    for (const double t : trajectory_breaks_) extent = std::max(extent, glm::length(trajectory.position(t)));
    const auto does_not_move = [&](const std::string& how) {
      if (parent_space && request_.scope == RetimeScope::unspecified)
        refuse_node_scope(fmt::format("its origin does not move relative to its parent in frames {}-{}{}",
                                      result_.first_frame, result_.last_frame, how));
      fail(node_place(), fmt::format("the origin of node \"{}\" does not move in frames {}-{}{}{}: no path to "
                                     "retime by distance{}",
                                     result_.node_name, result_.first_frame, result_.last_frame,
                                     parent_space ? " relative to its parent" : "", how,
                                     parent_space ? " (--scope animation retimes its world path)" : ""));
    };
    try {
      result_.timing = timing();
      anim::TimeWarp warp(std::move(trajectory), result_.timing);
      result_.length = warp.length();
      if (warp.length() < min_travel * extent)
        does_not_move(fmt::format(" (it travels {:.3g}, rounding noise)", warp.length()));
      return RetimeWarp(std::move(warp), velocity);
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      if (what.find("does not move") != std::string::npos) does_not_move("");
      fail("--timing", what);
    }
  }

  // One buffer, so that a .glb holds everything in its binary chunk.
  void merge_buffers() {
    if (model_.buffers.empty()) model_.buffers.emplace_back();
    std::vector<std::size_t> offsets(model_.buffers.size(), 0);
    std::vector<unsigned char>& first = model_.buffers[0].data;
    for (std::size_t i = 1; i < model_.buffers.size(); ++i) {
      while (first.size() % 4 != 0) first.push_back(0);
      offsets[i] = first.size();
      first.insert(first.end(), model_.buffers[i].data.begin(), model_.buffers[i].data.end());
    }
    for (tinygltf::BufferView& view : model_.bufferViews) {
      view.byteOffset += offsets[static_cast<std::size_t>(view.buffer)];
      view.buffer = 0;
    }
    model_.buffers.resize(1);
    model_.buffers[0].uri.clear();
  }

  // Images from files or data: URIs move into the buffer: the output is one self-contained file.
  void embed_images(GltfBuffer& buffer) {
    for (std::size_t i = 0; i < model_.images.size(); ++i) {
      tinygltf::Image& image = model_.images[i];
      if (image.bufferView >= 0) continue;
      const auto found = editable_.encoded_images.find(static_cast<int>(i));
      if (found == editable_.encoded_images.end()) continue;
      const std::vector<std::uint8_t>& bytes = found->second;
      if (image.mimeType.empty()) {
        // The loader decoded it, so it is a PNG or (anything else) a JPEG.
        image.mimeType = gltf::is_png(bytes) ? "image/png" : "image/jpeg";
      }
      image.bufferView = buffer.add_bytes(bytes);
      image.uri.clear();
    }
  }

  void key_channel(const RetimedChannel& retimed, const RetimeWarp& warp, GltfBuffer& buffer) {
    const gltf::Channel& channel = *retimed.channel;
    tinygltf::Animation& animation = model_.animations[retimed.animation];
    tinygltf::AnimationChannel& target = animation.channels[retimed.index];
    const tinygltf::AnimationSampler& original = animation.samplers[static_cast<std::size_t>(target.sampler)];
    const ChannelFunction function = channel_function(channel);
    const std::vector<double> keys_at = channel_key_times(channel);
    KeyTrack keys;
    if (original.interpolation == "STEP") {
      keys = retime_step(function, warp, keys_at, request_.fps);
    } else {
      std::vector<double> kinks = keys_at;
      kinks.insert(kinks.end(), trajectory_breaks_.begin(), trajectory_breaks_.end());
      keys = retime_smooth(function, warp,
                           retimed_key_times(warp, kinks, channel.start_frame, channel.end_frame, request_.fps),
                           refinement_for(channel, function, keys_at, request_.fps));
    }
    tinygltf::AnimationSampler sampler = original;  // its name and extras kept
    write_key_sampler(keys, request_.fps, buffer, sampler);
    const auto shared = std::count_if(animation.channels.begin(), animation.channels.end(),
                                      [&](const tinygltf::AnimationChannel& c) { return c.sampler == target.sampler; });
    if (shared == 1) {
      animation.samplers[static_cast<std::size_t>(target.sampler)] = std::move(sampler);
    } else {
      animation.samplers.push_back(std::move(sampler));
      target.sampler = static_cast<int>(animation.samplers.size() - 1);
    }
    result_.channels += 1;
    result_.keys += static_cast<int>(keys.size());
  }

  const RetimeRequest& request_;
  RetimeResult& result_;
  const gltf::EditableAsset& editable_;
  const gltf::Asset& asset_;
  tinygltf::Model& model_;
  std::size_t node_ = 0;
  std::vector<RetimedChannel> channels_;
  std::vector<const gltf::Channel*> played_;     // every played channel, in the order pace plays them
  std::vector<const gltf::Channel*> own_;        // the node's
  std::vector<const gltf::Channel*> chain_;      // the node's and its ancestors'
  std::vector<std::string> retimed_animations_;  // animation scope: the animations that move the node
  const gltf::Channel* translation_ = nullptr;
  std::optional<std::size_t> animated_ancestor_;
  std::vector<double> trajectory_breaks_;
};

}  // namespace

std::string_view retime_scope_name(RetimeScope scope) noexcept {
  switch (scope) {
    case RetimeScope::node: return "node";
    case RetimeScope::animation: return "animation";
    case RetimeScope::unspecified: break;
  }
  return "";
}

std::optional<RetimeScope> retime_scope_named(std::string_view name) noexcept {
  for (const RetimeScope scope : {RetimeScope::node, RetimeScope::animation})
    if (name == retime_scope_name(scope)) return scope;
  return std::nullopt;
}

RetimeResult retime_gltf(const RetimeRequest& request, GltfContainer container) {
  if (!(request.fps >= scene::scene_limits::min_fps && request.fps <= scene::scene_limits::max_fps)) {
    throw base::InputError(fmt::format("--fps {}: expected a frame rate from {} to {}", request.fps,
                                       scene::scene_limits::min_fps, scene::scene_limits::max_fps));
  }
  gltf::EditableAsset editable = gltf::load_editable_gltf(request.input, {.fps = request.fps});
  RetimeResult result;
  result.bytes = Retimer(request, editable, result).run(container);
  result.input = std::move(editable.asset);  // the retime only read it; the model holds what was rewritten
  return result;
}

}  // namespace pace::exporter
