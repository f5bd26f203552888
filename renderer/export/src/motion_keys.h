#pragma once
// Every motion of a scene baked to keys at its frames, as glTF CUBICSPLINE wants them: at frame n
// (stored at key_seconds(n, fps)) the value pace evaluates there, and the in- and out-tangents, the
// one-sided derivatives from the left and the right in units per frame (the sampler writer makes
// them per second), by the chain rule through anim's exact derivatives:
//   keyed channel      c(u(t)):     c'(u) · u'(t)                 (timing curve slope u')
//   path position      x(u(s(t))):  x'(u) · du/ds · ds/dt         (PositionMotion::velocity)
//   rotation channel   q(u(t)):     dq/du · u'(t)                 (hinge / Euler quaternions)
//   look-at camera     q(R(t)):     ½ (0, ω) q, ω from R' Rᵀ      (R' from P', L' by hand)
// A channel whose curves (and timing curve) only step is baked as STEP keys instead.

#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "pace/export/key_track.h"
#include "pace/scene/scene.h"

namespace pace::exporter {

// A node's TRS at the first frame, and the keys of the properties that move.
struct NodeMotion {
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
  glm::dvec3 scale{1.0};
  std::optional<KeyTrack> translation_keys;
  std::optional<KeyTrack> rotation_keys;
  std::optional<KeyTrack> scale_keys;
};

// The object's own TRS, translate(position) · rotate · scale (its pivot is a child node), at
// `frames` (t in frames, increasing). A single frame gives the pose there and no keys.
NodeMotion object_motion(const scene::Scene& scene, const scene::SceneObject& object, std::span<const double> frames);

// An asset mesh's morph weights at the first frame, and their keys when one of them is keyed.
struct WeightMotion {
  std::vector<double> first;
  std::optional<KeyTrack> keys;  // as many numbers per key as the mesh has targets
};

// The weights w_k(u(t)) of a Deformer at `frames` (t in frames, increasing), tangents w_k'(u) · u'(t).
WeightMotion weight_motion(const scene::Scene& scene, std::span<const anim::ScalarChannel> weights,
                           std::span<const double> frames);

// The camera as a node: translation at its position, rotation looking at look_at with `up`
// (glTF cameras look down their local −Z with +Y up). Throws InputError naming the frame where the
// camera looks at its own position or along `up`.
NodeMotion camera_motion(const scene::Scene& scene, std::span<const double> frames);

}  // namespace pace::exporter
