#include "world_origin.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace pace::exporter {
namespace {

// dR/dτ of the rotation matrix of unit q(τ): column i is d/dτ (q e_i q̄) = q′ e_i q̄ + q e_i q̄′.
glm::dmat3 rotation_matrix_rate(const glm::dquat& q, const glm::dquat& rate) noexcept {
  glm::dmat3 result(0.0);
  for (int i = 0; i < 3; ++i) {
    glm::dvec3 unit(0.0);
    unit[i] = 1.0;
    const glm::dquat axis(0.0, unit.x, unit.y, unit.z);  // (w, x, y, z): the pure quaternion e_i
    const glm::dquat column = rate * axis * glm::conjugate(q) + q * axis * glm::conjugate(rate);
    result[i] = glm::dvec3(column.x, column.y, column.z);
  }
  return result;
}

// A 4×4 matrix with `linear` as its 3×3 part and zeros elsewhere (a derivative of an affine matrix).
glm::dmat4 linear_part(const glm::dmat3& linear) noexcept {
  glm::dmat4 result(0.0);
  for (int c = 0; c < 3; ++c) result[c] = glm::dvec4(linear[c], 0.0);
  return result;
}

}  // namespace

WorldOrigin::WorldOrigin(const gltf::Asset& asset, std::size_t node, std::span<const gltf::Channel* const> played,
                         bool parent_space) {
  std::vector<std::size_t> nodes{node};
  if (!parent_space)
    for (auto parent = asset.nodes[node].parent; parent; parent = asset.nodes[*parent].parent) nodes.push_back(*parent);
  std::reverse(nodes.begin(), nodes.end());
  for (const std::size_t index : nodes) {
    const gltf::Node& source = asset.nodes[index];
    Level level;
    level.translation = source.translation;
    level.rotation = source.rotation;
    level.scale = source.scale;
    level.rest = source.matrix ? *source.matrix
                               : glm::translate(glm::dmat4(1.0), source.translation) * glm::mat4_cast(source.rotation) *
                                     glm::scale(glm::dmat4(1.0), source.scale);
    const bool own = index == node;
    for (const gltf::Channel* channel : played) {
      if (channel->node != index) continue;
      if (channel->path == gltf::TargetPath::translation) level.moving_translation = channel;
      // The node's own rotation and scale turn and size what hangs below it, not its origin.
      if (channel->path == gltf::TargetPath::rotation && !own) level.moving_rotation = channel;
      if (channel->path == gltf::TargetPath::scale && !own) level.moving_scale = channel;
    }
    levels_.push_back(level);
  }
}

WorldOrigin::Transform WorldOrigin::local(const Level& level, double tau, anim::Side side) noexcept {
  if (!level.moving_translation && !level.moving_rotation && !level.moving_scale) return {level.rest, glm::dmat4(0.0)};
  glm::dvec3 translation = level.translation, translation_rate(0.0), scale = level.scale, scale_rate(0.0);
  glm::dquat rotation = level.rotation, rotation_rate(0, 0, 0, 0);
  if (level.moving_translation) {
    const anim::Vec3Sample s = level.moving_translation->vector->evaluate(tau, side);
    translation = s.value;
    translation_rate = s.slope;
  }
  if (level.moving_rotation) {
    const anim::QuaternionSample s = level.moving_rotation->rotation->sample(tau, side);
    rotation = s.rotation;
    rotation_rate = s.rate;
  }
  if (level.moving_scale) {
    const anim::Vec3Sample s = level.moving_scale->vector->evaluate(tau, side);
    scale = s.value;
    scale_rate = s.slope;
  }
  const glm::dmat4 t = glm::translate(glm::dmat4(1.0), translation);
  const glm::dmat4 r = glm::mat4_cast(rotation);
  const glm::dmat4 s = glm::scale(glm::dmat4(1.0), scale);
  glm::dmat4 t_rate(0.0);
  t_rate[3] = glm::dvec4(translation_rate, 0.0);
  const glm::dmat4 r_rate = linear_part(rotation_matrix_rate(rotation, rotation_rate));
  const glm::dmat4 s_rate = linear_part(glm::dmat3(glm::scale(glm::dmat4(1.0), scale_rate)));
  return {t * r * s, t_rate * r * s + t * r_rate * s + t * r * s_rate};
}

WorldOrigin::Transform WorldOrigin::chain(double tau, anim::Side side) const noexcept {
  Transform total;
  for (std::size_t k = 0; k + 1 < levels_.size(); ++k) {
    const Transform next = local(levels_[k], tau, side);
    total = {total.matrix * next.matrix, total.rate * next.matrix + total.matrix * next.rate};
  }
  return total;
}

glm::dvec3 WorldOrigin::position(double tau) const noexcept {
  const Level& node = levels_.back();
  const glm::dvec3 translation =
      node.moving_translation ? node.moving_translation->vector->evaluate(tau) : glm::dvec3(node.rest[3]);
  return glm::dvec3(chain(tau, anim::Side::right).matrix * glm::dvec4(translation, 1.0));
}

glm::dvec3 WorldOrigin::velocity(double tau, anim::Side side) const noexcept {
  const Level& node = levels_.back();
  glm::dvec3 translation(node.rest[3]), translation_rate(0.0);
  if (node.moving_translation) {
    const anim::Vec3Sample s = node.moving_translation->vector->evaluate(tau, side);
    translation = s.value;
    translation_rate = s.slope;
  }
  const Transform parents = chain(tau, side);
  return glm::dvec3(parents.rate * glm::dvec4(translation, 1.0) + parents.matrix * glm::dvec4(translation_rate, 0.0));
}

std::vector<double> channel_key_times(const gltf::Channel& channel) {
  std::vector<double> times;
  if (channel.rotation) {
    for (const anim::QuaternionKey& key : channel.rotation->keys()) times.push_back(key.time);
  } else {
    const anim::Curve* curve = channel.vector ? channel.vector->component(0).curve() : channel.weights.front().curve();
    for (const anim::Knot& knot : curve->knots()) times.push_back(knot.time);
  }
  return times;
}

std::vector<double> WorldOrigin::key_times() const {
  std::vector<double> times;
  const auto add = [&](const gltf::Channel* channel) {
    if (channel == nullptr) return;
    const std::vector<double> keys = channel_key_times(*channel);
    times.insert(times.end(), keys.begin(), keys.end());
  };
  for (const Level& level : levels_) {
    add(level.moving_translation);
    add(level.moving_rotation);
    add(level.moving_scale);
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

bool WorldOrigin::animated() const noexcept {
  return std::any_of(levels_.begin(), levels_.end(), [](const Level& level) {
    return level.moving_translation || level.moving_rotation || level.moving_scale;
  });
}

}  // namespace pace::exporter
