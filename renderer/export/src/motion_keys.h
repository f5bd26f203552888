#pragma once
// Every motion of a scene baked to keys at its frames, as glTF CUBICSPLINE wants them: at frame n
// (time n / fps seconds) the value pace evaluates there, and the in- and out-tangents, the one-sided
// derivatives from the left and the right in units per second, by the chain rule through anim's
// exact derivatives:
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

#include "pace/scene/scene.h"

namespace pace::render {

// Keys of one animated property at every baked frame.
struct KeyTrack {
  int width = 3;      // components per key: 3 (translation, scale) or 4 (rotation x, y, z, w)
  bool step = false;  // STEP interpolation: values only, no tangents
  std::vector<glm::dvec4> values;
  std::vector<glm::dvec4> in_tangents;   // per second; empty for STEP
  std::vector<glm::dvec4> out_tangents;  // per second; empty for STEP
};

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
NodeMotion object_motion(const Scene& scene, const SceneObject& object, std::span<const double> frames);

// Morph target weights at every baked frame: as many per key as the mesh has targets.
struct WeightTrack {
  bool step = false;                              // STEP interpolation: values only
  std::vector<std::vector<double>> values;        // per key
  std::vector<std::vector<double>> in_tangents;   // per key, per second; empty for STEP
  std::vector<std::vector<double>> out_tangents;  // per key, per second; empty for STEP
};

// An asset mesh's morph weights at the first frame, and their keys when one of them is keyed.
struct WeightMotion {
  std::vector<double> first;
  std::optional<WeightTrack> keys;
};

// The weights w_k(u(t)) of a Deformer at `frames` (t in frames, increasing), tangents w_k'(u) · u'(t).
WeightMotion weight_motion(const Scene& scene, std::span<const anim::ScalarChannel> weights,
                           std::span<const double> frames);

// The camera as a node: translation at its position, rotation looking at look_at with `up`
// (glTF cameras look down their local −Z with +Y up). Throws InputError naming the frame where the
// camera looks at its own position or along `up`.
NodeMotion camera_motion(const Scene& scene, std::span<const double> frames);

// The rotation of a look-at camera: columns right, up and −forward.
glm::dmat3 look_at_rotation(glm::dvec3 position, glm::dvec3 look_at, glm::dvec3 up) noexcept;

}  // namespace pace::render
