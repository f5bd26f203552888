#pragma once
// Channels: what moves, for the scene layer. A channel maps the parameter u of the timing curve it
// follows (by name; empty = the global timing) to a value. Channels hold no timing logic: the
// scene layer turns time into u and passes it in.
#include <array>
#include <string>
#include <variant>

#include <glm/vec3.hpp>

#include "pace/anim/curve.h"

namespace pace::anim {

// A constant or a Curve. evaluate() never throws and never returns NaN.
class ScalarChannel {
 public:
  // Throws std::invalid_argument if the constant is not finite.
  explicit ScalarChannel(double constant = 0.0, std::string timing = {});
  explicit ScalarChannel(Curve curve, std::string timing = {});

  double evaluate(double u) const noexcept;
  bool is_constant() const noexcept { return std::holds_alternative<double>(source_); }
  const Curve* curve() const noexcept { return std::get_if<Curve>(&source_); }

  std::string timing;  // name of the timing curve this channel follows; empty = global

 private:
  std::variant<double, Curve> source_;
};

// Three scalar channels evaluated at the same u: a scale per axis, an RGB colour. The components'
// own `timing` fields are not consulted by evaluate(); this channel's `timing` is the one to follow.
class Vec3Channel {
 public:
  explicit Vec3Channel(glm::dvec3 constant = glm::dvec3(0.0), std::string timing = {});
  Vec3Channel(ScalarChannel x, ScalarChannel y, ScalarChannel z, std::string timing = {});

  glm::dvec3 evaluate(double u) const noexcept;
  const ScalarChannel& component(int axis) const noexcept { return components_[axis]; }

  std::string timing;

 private:
  std::array<ScalarChannel, 3> components_;
};

}  // namespace pace::anim
