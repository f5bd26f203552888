#pragma once
// A rotation keyed as unit quaternions over time: glTF's rotation sampler, with its three
// interpolations. STEP holds each key until the next; LINEAR is spherical linear interpolation
// along the shorter arc; CUBICSPLINE (Interpolation::hermite here) is the cubic Hermite curve on
// the four components with each key's in- and out-tangent, normalised after. Before the first key
// the curve holds the first key's value, after the last key the last one's; at a key's own time it
// gives that key's (normalised) value exactly.

#include <cstddef>
#include <span>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "pace/anim/knot.h"
#include "pace/anim/side.h"

namespace pace::anim {

// glm's quaternion constructor takes (w, x, y, z); this one takes (x, y, z, w), glTF's order.
constexpr glm::dquat quaternion_xyzw(double x, double y, double z, double w) noexcept { return {w, x, y, z}; }

// A rotation and its derivative.
struct QuaternionSample {
  glm::dquat rotation;  // unit length
  glm::dquat rate;      // d rotation / d parameter (the curve's time, or a channel's u)
};

struct QuaternionKey {
  double time = 0;                     // in the curve's time unit (frames for channels)
  glm::dquat value{1, 0, 0, 0};        // need not be unit on input: the curve normalises it
  glm::dquat in_tangent{0, 0, 0, 0};   // hermite: d value / d time arriving at the key
  glm::dquat out_tangent{0, 0, 0, 0};  // hermite: d value / d time leaving the key
};

// The unit quaternion between unit quaternions a (s = 0) and b (s = 1) along the shorter great
// arc: when a · b < 0, -b stands for b (the same rotation). s is not clamped. Nearly equal keys
// (an angle below ~1e-8 radians) interpolate linearly and normalise, where slerp's sin(θ) in the
// denominator would lose every digit.
glm::dquat slerp_shortest(const glm::dquat& a, const glm::dquat& b, double s) noexcept;

class QuaternionCurve {
 public:
  // Throws std::invalid_argument naming the key ("knot 2: ...") for a non-finite or out-of-range
  // number (as Curve: magnitudes within 1e100, times strictly increasing and at least 1e-50
  // apart), a zero quaternion value, an unknown interpolation, or no key at all. Values are
  // normalised; tangents are kept as given (they are derivatives, not rotations).
  QuaternionCurve(std::vector<QuaternionKey> keys, Interpolation interpolation);

  // The unit quaternion at t. Never throws, never NaN: a NaN t reads as start_time(), and a
  // cubic that passes through zero (possible only with wild tangents) falls back to slerp.
  [[nodiscard]] glm::dquat value(double t) const noexcept;

  // value(t) and its exact derivative d/dt, one-sided from `side` at a key's time (where keys
  // meet with different tangents, or STEP jumps: the left side is the limit from before, its
  // value the previous key's for STEP). Zero rate before the first key, after the last and on
  // STEP. LINEAR: the derivative of slerp along the great arc; CUBICSPLINE: of the normalised
  // cubic p/|p|, (p' − q (q·p')) / |p|.
  [[nodiscard]] QuaternionSample sample(double t, Side side) const noexcept;

  [[nodiscard]] std::span<const QuaternionKey> keys() const noexcept { return keys_; }
  [[nodiscard]] Interpolation interpolation() const noexcept { return interpolation_; }
  [[nodiscard]] double start_time() const noexcept { return keys_.front().time; }
  [[nodiscard]] double end_time() const noexcept { return keys_.back().time; }

 private:
  // The key interval [t_i, t_i+1) holding t, for start_time() <= t < end_time().
  [[nodiscard]] std::size_t segment_at(double t) const noexcept;

  std::vector<QuaternionKey> keys_;
  std::vector<double> times_;  // keys_[i].time, contiguous for the binary search
  Interpolation interpolation_;
};

}  // namespace pace::anim
