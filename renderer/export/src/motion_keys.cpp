#include "motion_keys.h"

#include <cmath>
#include <string>
#include <variant>

#include <fmt/core.h>

#include "pace/anim/rotation_rate.h"
#include "pace/anim/side.h"
#include "pace/base/input_error.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/world/look_at.h"

namespace pace::exporter {
namespace {

using anim::Side;

Side opposite(Side side) noexcept { return side == Side::left ? Side::right : Side::left; }

const anim::ParameterTiming& timing_named(const scene::Scene& scene, const std::string& name) {
  // Names were checked against the registry when the scene was read.
  if (name.empty() || !scene.timings.contains(name)) return scene.timings.global();
  return scene.timings.find(name);
}

// The parameter u a channel following `name` sees at t, du/dt from `side`, and the side of u that
// side of t reaches (the other one where the timing runs backwards).
struct TimingAt {
  double u;
  double rate;  // du/dt, per frame
  Side side_in_u;
};

TimingAt timing_at(const scene::Scene& scene, const std::string& name, double t, Side side) {
  const anim::ParameterTiming& timing = timing_named(scene, name);
  const double rate = timing.parameter_rate(t, side);
  return {timing.parameter_at(t), rate, rate < 0.0 ? opposite(side) : side};
}

// A curve that only holds values between knots (or no curve: a constant).
bool only_steps(const anim::Curve* curve) noexcept {
  if (curve == nullptr) return true;
  const auto knots = curve->knots();
  for (std::size_t i = 0; i + 1 < knots.size(); ++i)
    if (knots[i].interpolation != anim::Interpolation::step) return false;
  return true;
}

// A timing u(t) that only steps makes every channel following it step too.
bool timing_steps(const scene::Scene& scene, const std::string& name) {
  const anim::Curve* curve = timing_named(scene, name).curve();
  return curve != nullptr && only_steps(curve);
}

bool channel_steps(const scene::Scene& scene, const anim::Vec3Channel& channel) {
  if (timing_steps(scene, channel.timing)) return true;
  for (int axis = 0; axis < 3; ++axis)
    if (!only_steps(channel.component(axis).curve())) return false;
  return true;
}

// Whether a rotation channel moves, and whether it only steps; one overload per kind, so a new
// kind fails to compile here until it has one.
struct RotationMoves {
  bool operator()(const anim::HingeRotation& hinge) const { return !hinge.angle_degrees().is_constant(); }
  bool operator()(const anim::EulerRotation& euler) const {
    for (const anim::ScalarChannel& angle : euler.angles_degrees())
      if (!angle.is_constant()) return true;
    return false;
  }
  bool operator()(const anim::QuaternionRotation& keyed) const {
    const anim::QuaternionCurve* curve = keyed.curve();
    if (curve == nullptr) return false;
    for (const anim::QuaternionKey& key : curve->keys())
      if (key.value != curve->keys().front().value) return true;
    return false;
  }
};

struct RotationOnlySteps {
  bool operator()(const anim::HingeRotation& hinge) const { return only_steps(hinge.angle_degrees().curve()); }
  bool operator()(const anim::EulerRotation& euler) const {
    for (const anim::ScalarChannel& angle : euler.angles_degrees())
      if (!only_steps(angle.curve())) return false;
    return true;
  }
  bool operator()(const anim::QuaternionRotation& keyed) const {
    return keyed.curve() == nullptr || keyed.curve()->interpolation() == anim::Interpolation::step;
  }
};

bool rotation_moves(const anim::RotationChannel& rotation) { return std::visit(RotationMoves{}, rotation); }

bool rotation_steps(const scene::Scene& scene, const anim::RotationChannel& rotation) {
  return timing_steps(scene, anim::timing_of(rotation)) || std::visit(RotationOnlySteps{}, rotation);
}

bool point_moves(const scene::PointMotion& motion) {
  if (const auto* keyed = std::get_if<anim::Vec3Channel>(&motion)) return !keyed->is_constant();
  return std::holds_alternative<anim::PositionMotion>(motion);
}

bool point_steps(const scene::Scene& scene, const scene::PointMotion& motion) {
  const auto* keyed = std::get_if<anim::Vec3Channel>(&motion);
  return keyed != nullptr && channel_steps(scene, *keyed);
}

// A value at t and its one-sided derivatives there, per frame.
struct Sampled {
  glm::dvec4 value{0.0};
  glm::dvec4 left{0.0};
  glm::dvec4 right{0.0};
};

glm::dvec4 as4(glm::dvec3 v) noexcept { return {v, 0.0}; }
glm::dvec4 as4(glm::dquat q) noexcept { return {q.x, q.y, q.z, q.w}; }  // glTF order x, y, z, w

// c(u(t)) and c'(u) · u'(t) from each side.
Sampled keyed_sample(const scene::Scene& scene, const anim::Vec3Channel& channel, double t) {
  Sampled sample;
  sample.value = as4(channel.evaluate(timing_at(scene, channel.timing, t, Side::right).u));
  for (const Side side : {Side::left, Side::right}) {
    const TimingAt timing = timing_at(scene, channel.timing, t, side);
    const glm::dvec4 rate = as4(channel.evaluate(timing.u, timing.side_in_u).slope * timing.rate);
    (side == Side::left ? sample.left : sample.right) = rate;
  }
  return sample;
}

Sampled point_sample(const scene::Scene& scene, const scene::PointMotion& motion, double t) {
  if (const auto* keyed = std::get_if<anim::Vec3Channel>(&motion)) return keyed_sample(scene, *keyed, t);
  Sampled sample;
  sample.value = as4(scene::evaluate_point(scene, motion, t));
  if (const auto* path = std::get_if<anim::PositionMotion>(&motion)) {
    sample.left = as4(path->velocity(t, Side::left));
    sample.right = as4(path->velocity(t, Side::right));
  }
  return sample;
}

// q(u(t)) and dq/du · u'(t) from each side.
Sampled rotation_sample(const scene::Scene& scene, const anim::RotationChannel& rotation, double t) {
  const std::string& timing_name = anim::timing_of(rotation);
  Sampled sample;
  // A knot's own value is the right limit (Curve::value), so the key's value is too.
  sample.value =
      as4(anim::evaluate_quaternion(rotation, timing_at(scene, timing_name, t, Side::right).u, Side::right).rotation);
  for (const Side side : {Side::left, Side::right}) {
    const TimingAt timing = timing_at(scene, timing_name, t, side);
    const glm::dquat rate = anim::evaluate_quaternion(rotation, timing.u, timing.side_in_u).rate * timing.rate;
    (side == Side::left ? sample.left : sample.right) = as4(rate);
  }
  return sample;
}

// The keys of one property at every frame, tangents per frame.
template <class Sample>
KeyTrack bake(std::span<const double> frames, KeyedPath path, bool step, Sample&& sample) {
  KeyTrack track;
  track.path = path;
  track.width = path == KeyedPath::rotation ? 4 : 3;
  track.step = step;
  const auto push = [&](std::vector<double>& into, glm::dvec4 v) {
    for (int c = 0; c < track.width; ++c) into.push_back(v[c]);
  };
  for (const double t : frames) {
    const Sampled s = sample(t);
    track.times.push_back(t);
    push(track.values, s.value);
    if (step) continue;
    push(track.in_tangents, s.left);
    push(track.out_tangents, s.right);
  }
  return track;
}

// q and −q are one rotation, but the spline between keys must not cross to the other sign.
void keep_one_hemisphere(KeyTrack& track) noexcept {
  const auto width = static_cast<std::size_t>(track.width);
  const auto flip = [&](std::vector<double>& numbers, std::size_t k) {
    for (std::size_t c = 0; c < width; ++c) numbers[k * width + c] = -numbers[k * width + c];
  };
  for (std::size_t k = 1; k < track.size(); ++k) {
    double dot = 0;
    for (std::size_t c = 0; c < width; ++c) dot += track.values[k * width + c] * track.values[(k - 1) * width + c];
    if (dot >= 0.0) continue;
    flip(track.values, k);
    if (track.step) continue;
    flip(track.in_tangents, k);
    flip(track.out_tangents, k);
  }
}

glm::dquat quaternion_of(glm::dvec4 xyzw) noexcept { return glm::dquat(xyzw.w, xyzw.x, xyzw.y, xyzw.z); }

}  // namespace

NodeMotion object_motion(const scene::Scene& scene, const scene::SceneObject& object, std::span<const double> frames) {
  NodeMotion motion;
  const double first = frames.front();
  const bool animated = frames.size() >= 2;  // one frame is a pose: glTF keys need two
  motion.translation = scene::evaluate_point(scene, object.position, first);
  if (animated && point_moves(object.position)) {
    motion.translation_keys = bake(frames, KeyedPath::translation, point_steps(scene, object.position),
                                   [&](double t) { return point_sample(scene, object.position, t); });
  }
  if (object.rotation) {
    const anim::RotationChannel& rotation = *object.rotation;
    motion.rotation = quaternion_of(rotation_sample(scene, rotation, first).value);
    if (animated && rotation_moves(rotation)) {
      motion.rotation_keys = bake(frames, KeyedPath::rotation, rotation_steps(scene, rotation),
                                  [&](double t) { return rotation_sample(scene, rotation, t); });
      keep_one_hemisphere(*motion.rotation_keys);
    }
  }
  motion.scale = object.scale.evaluate(timing_at(scene, object.scale.timing, first, Side::right).u);
  if (animated && !object.scale.is_constant()) {
    motion.scale_keys = bake(frames, KeyedPath::scale, channel_steps(scene, object.scale),
                             [&](double t) { return keyed_sample(scene, object.scale, t); });
  }
  return motion;
}

WeightMotion weight_motion(const scene::Scene& scene, std::span<const anim::ScalarChannel> weights,
                           std::span<const double> frames) {
  WeightMotion motion;
  bool moves = false;
  bool steps = true;
  for (const anim::ScalarChannel& weight : weights) {
    motion.first.push_back(weight.evaluate(timing_at(scene, weight.timing, frames.front(), Side::right).u));
    if (weight.is_constant()) continue;
    moves = true;
    steps = steps && (timing_steps(scene, weight.timing) || only_steps(weight.curve()));
  }
  if (frames.size() < 2 || !moves) return motion;  // one frame is a pose: glTF keys need two
  KeyTrack& track = motion.keys.emplace();
  track.path = KeyedPath::weights;
  track.width = static_cast<int>(weights.size());
  track.step = steps;
  for (const double t : frames) {
    track.times.push_back(t);
    for (const anim::ScalarChannel& weight : weights) {
      track.values.push_back(weight.evaluate(timing_at(scene, weight.timing, t, Side::right).u));
      if (steps) continue;
      for (const Side side : {Side::left, Side::right}) {
        const TimingAt timing = timing_at(scene, weight.timing, t, side);
        const double rate = weight.evaluate(timing.u, timing.side_in_u).slope * timing.rate;  // per frame
        (side == Side::left ? track.in_tangents : track.out_tangents).push_back(rate);
      }
    }
  }
  return motion;
}

NodeMotion camera_motion(const scene::Scene& scene, std::span<const double> frames) {
  const scene::SceneCamera& camera = scene.camera;
  // A unit up: the rates below scale with it as c does, so only its direction matters.
  const glm::dvec3 up = glm::normalize(camera.up);
  // R = [r, u, −f] with f = d/|d|, d = L − P; r = c/|c|, c = f × up; u = r × f (world::look_at_basis),
  // and their rates: f' = (d' − f (f·d')) / |d|, r' = (c' − r (r·c')) / |c| with c' = f' × up,
  // u' = r' × f + r × f'.
  const auto sample = [&](double t) {
    const Sampled position = point_sample(scene, camera.position, t);
    const Sampled target = point_sample(scene, camera.look_at, t);
    const world::LookAtBasis basis =
        world::look_at_basis(glm::dvec3(position.value), glm::dvec3(target.value), camera.up);
    if (basis.failure != world::LookAtBasis::Failure::none)
      throw base::InputError(
          fmt::format("{}: /camera: at frame {} the camera looks at its own position or along its up "
                      "vector, so it has no orientation to export",
                      scene.file, t));
    const glm::dvec3 f = basis.forward;
    const glm::dvec3 r = basis.right;
    const double distance = glm::length(glm::dvec3(target.value - position.value));
    const double c_length = glm::length(glm::cross(f, up));
    const glm::dmat3 rotation = world::look_at_rotation(basis);
    const glm::dquat q = glm::quat_cast(rotation);
    Sampled out;
    out.value = as4(glm::dvec3(position.value));
    Sampled turn;
    turn.value = as4(q);
    for (const Side side : {Side::left, Side::right}) {
      const glm::dvec3 d_rate = glm::dvec3((side == Side::left ? target.left : target.right) -
                                           (side == Side::left ? position.left : position.right));
      const glm::dvec3 f_rate = (d_rate - f * glm::dot(f, d_rate)) / distance;
      const glm::dvec3 c_rate = glm::cross(f_rate, up);
      const glm::dvec3 r_rate = (c_rate - r * glm::dot(r, c_rate)) / c_length;
      const glm::dvec3 u_rate = glm::cross(r_rate, f) + glm::cross(r, f_rate);
      const glm::dvec3 omega = anim::angular_velocity(rotation, glm::dmat3(r_rate, u_rate, -f_rate));
      (side == Side::left ? turn.left : turn.right) = as4(anim::quaternion_rate(q, omega));
      (side == Side::left ? out.left : out.right) = side == Side::left ? position.left : position.right;
    }
    return std::pair{out, turn};
  };
  NodeMotion motion;
  const auto [first_position, first_turn] = sample(frames.front());
  motion.translation = glm::dvec3(first_position.value);
  motion.rotation = quaternion_of(first_turn.value);
  const bool animated = frames.size() >= 2;  // one frame is a pose: glTF keys need two
  const bool moves = animated && (point_moves(camera.position) || point_moves(camera.look_at));
  if (animated && point_moves(camera.position)) {
    motion.translation_keys = bake(frames, KeyedPath::translation, point_steps(scene, camera.position),
                                   [&](double t) { return sample(t).first; });
  }
  if (moves) {
    const bool steps = (!point_moves(camera.position) || point_steps(scene, camera.position)) &&
                       (!point_moves(camera.look_at) || point_steps(scene, camera.look_at));
    motion.rotation_keys = bake(frames, KeyedPath::rotation, steps, [&](double t) { return sample(t).second; });
    keep_one_hemisphere(*motion.rotation_keys);
  }
  return motion;
}

}  // namespace pace::exporter
