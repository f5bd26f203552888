#pragma once
// Channels: what moves, for the scene layer. A channel maps the parameter u of the timing curve it
// follows (by name; empty = the global timing) to a value. Channels hold no timing logic: the
// scene layer turns time into u and passes it in.
#include <array>
#include <string>
#include <variant>

#include <glm/vec3.hpp>

#include "pace/anim/curve.h"
#include "pace/anim/side.h"

namespace pace::anim {

// A constant or a Curve. evaluate() never throws and never returns NaN.
class ScalarChannel {
 public:
  // Throws std::invalid_argument if the constant is not finite.
  explicit ScalarChannel(double constant = 0.0, std::string timing = {});
  explicit ScalarChannel(Curve curve, std::string timing = {});

  double evaluate(double u) const noexcept;
  // The value and d value / du at u, the slope's one-sided limit from `side` at a kink (a constant: 0).
  CurveSample evaluate(double u, Side side) const noexcept;
  bool is_constant() const noexcept { return std::holds_alternative<double>(source_); }
  const Curve* curve() const noexcept { return std::get_if<Curve>(&source_); }

  std::string timing;  // name of the timing curve this channel follows; empty = global

 private:
  std::variant<double, Curve> source_;
};

struct Vec3Sample {
  glm::dvec3 value;
  glm::dvec3 slope;  // d value / du
};

// Three scalar channels evaluated at the same u: a scale per axis, an RGB colour. The components'
// own `timing` fields are not consulted by evaluate(); this channel's `timing` is the one to follow.
class Vec3Channel {
 public:
  explicit Vec3Channel(glm::dvec3 constant = glm::dvec3(0.0), std::string timing = {});
  Vec3Channel(ScalarChannel x, ScalarChannel y, ScalarChannel z, std::string timing = {});

  glm::dvec3 evaluate(double u) const noexcept;
  // Value and d value / du, one-sided from `side` at a kink of any component.
  Vec3Sample evaluate(double u, Side side) const noexcept;
  // Whether every component is a constant.
  bool is_constant() const noexcept;
  const ScalarChannel& component(int axis) const noexcept { return components_[axis]; }

  std::string timing;

 private:
  std::array<ScalarChannel, 3> components_;
};

}  // namespace pace::anim
