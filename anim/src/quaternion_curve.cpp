#include "pace/anim/quaternion_curve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "knot_checks.h"
#include "number_text.h"
#include "pace/anim/hermite.h"

namespace pace::anim {
namespace {

using detail::knot_label;
using detail::require_representable;

// Below this angle between the keys (radians, on the unit 4-sphere) slerp's weights
// sin(kΩ) / sin(Ω) equal k to within Ω² ~ 1e-12, so linear interpolation is as exact and stable.
constexpr double linear_below_angle = 1e-6;

void require_representable(std::size_t key, const char* what, const glm::dquat& q) {
  const char* names[] = {"x", "y", "z", "w"};
  const double components[] = {q.x, q.y, q.z, q.w};
  for (int i = 0; i < 4; ++i) require_representable(key, (std::string(what) + "." + names[i]).c_str(), components[i]);
}

void validate_key(std::span<const QuaternionKey> keys, std::size_t i) {
  const QuaternionKey& k = keys[i];
  require_representable(i, "time", k.time);
  require_representable(i, "value", k.value);
  require_representable(i, "in_tangent", k.in_tangent);
  require_representable(i, "out_tangent", k.out_tangent);
  if (!(glm::length(k.value) > 0.0)) throw std::invalid_argument(knot_label(i) + ": the quaternion is zero");
  if (i > 0 && !(k.time > keys[i - 1].time))
    throw std::invalid_argument(knot_label(i) + ": time " + detail::number_text(k.time) + " is not after " +
                                knot_label(i - 1) + "'s time " + detail::number_text(keys[i - 1].time));
  if (i > 0) detail::require_spacing(i, keys[i - 1].time, k.time);
}

// The great arc from unit quaternion a to b the short way: b or −b (the same rotation), whichever
// is nearer a, and the angle between them on the unit 4-sphere — from the chord and its
// complement, accurate at every angle, where acos(a · b) loses half the digits near 0.
struct ShortArc {
  glm::dquat near_b;
  double angle;
};

ShortArc short_arc(const glm::dquat& a, const glm::dquat& b) noexcept {
  const glm::dquat near_b = glm::dot(a, b) < 0.0 ? -b : b;
  return {near_b, 2.0 * std::atan2(glm::length(a - near_b), glm::length(a + near_b))};
}

// The Hermite cubic on each component between keys a and b, h apart, at s in [0, 1] (glTF's
// CUBICSPLINE: tangents scaled by the key interval), and its derivative d/ds.
glm::dquat hermite_cubic(const QuaternionKey& a, const QuaternionKey& b, double h, double s) noexcept {
  const HermiteBasis w = hermite_basis(s);
  return a.value * w.h00 + a.out_tangent * (h * w.h10) + b.value * w.h01 + b.in_tangent * (h * w.h11);
}

glm::dquat hermite_cubic_rate(const QuaternionKey& a, const QuaternionKey& b, double h, double s) noexcept {
  const HermiteBasis w = hermite_basis(s);
  return a.value * w.d00 + a.out_tangent * (h * w.d10) + b.value * w.d01 + b.in_tangent * (h * w.d11);
}

}  // namespace

glm::dquat slerp_shortest(const glm::dquat& a, const glm::dquat& b, double s) noexcept {
  const auto [near_b, angle] = short_arc(a, b);
  if (angle < linear_below_angle) return glm::normalize(a * (1.0 - s) + near_b * s);
  const double inverse_sine = 1.0 / std::sin(angle);
  return a * (std::sin((1.0 - s) * angle) * inverse_sine) + near_b * (std::sin(s * angle) * inverse_sine);
}

QuaternionCurve::QuaternionCurve(std::vector<QuaternionKey> keys, Interpolation interpolation)
    : keys_(std::move(keys)), interpolation_(interpolation) {
  if (keys_.empty()) throw std::invalid_argument("a quaternion curve needs at least 1 knot, got 0");
  detail::require_known(0, interpolation);
  for (std::size_t i = 0; i < keys_.size(); ++i) validate_key(keys_, i);
  times_.reserve(keys_.size());
  for (QuaternionKey& key : keys_) {
    key.value = glm::normalize(key.value);
    times_.push_back(key.time);
  }
}

std::size_t QuaternionCurve::segment_at(double t) const noexcept {
  const auto after_t = std::upper_bound(times_.begin(), times_.end(), t);
  return static_cast<std::size_t>(after_t - times_.begin()) - 1;
}

glm::dquat QuaternionCurve::value(double t) const noexcept {
  if (std::isnan(t)) t = start_time();
  if (t <= start_time()) return keys_.front().value;
  if (t >= end_time()) return keys_.back().value;
  const std::size_t i = segment_at(t);
  const QuaternionKey& a = keys_[i];
  const QuaternionKey& b = keys_[i + 1];
  if (t == a.time || interpolation_ == Interpolation::step) return a.value;
  const double h = b.time - a.time;
  const double s = (t - a.time) / h;
  if (interpolation_ == Interpolation::linear) return slerp_shortest(a.value, b.value, s);
  // The Hermite cubic on the components, then back onto the unit sphere.
  const glm::dquat cubic = hermite_cubic(a, b, h, s);
  const double length = glm::length(cubic);
  if (!(length > 1e-12) || !std::isfinite(length)) return slerp_shortest(a.value, b.value, s);
  return cubic / length;
}

QuaternionSample QuaternionCurve::sample(double t, Side side) const noexcept {
  constexpr glm::dquat still(0.0, 0.0, 0.0, 0.0);
  if (std::isnan(t)) t = start_time();
  if (t < start_time() || (t == start_time() && side == Side::left)) return {keys_.front().value, still};
  if (t > end_time() || (t == end_time() && side == Side::right)) return {keys_.back().value, still};
  if (keys_.size() == 1) return {keys_.front().value, still};
  // The key interval holding t: [t_i, t_i+1) from the right, (t_i, t_i+1] from the left.
  const std::size_t i =
      side == Side::right
          ? segment_at(t)
          : static_cast<std::size_t>(std::lower_bound(times_.begin(), times_.end(), t) - times_.begin()) - 1;
  const QuaternionKey& a = keys_[i];
  const QuaternionKey& b = keys_[i + 1];
  if (interpolation_ == Interpolation::step) return {a.value, still};
  const double h = b.time - a.time;
  const double s = (t - a.time) / h;
  // q = p / |p| on the unit sphere: q' = (p' − q (q · p')) / |p|, per unit of s.
  const auto normalised = [&](const glm::dquat& p, const glm::dquat& p_rate) -> QuaternionSample {
    const double length = glm::length(p);
    const glm::dquat q = p / length;
    return {q, (p_rate - q * glm::dot(q, p_rate)) * (1.0 / (length * h))};
  };
  const auto slerp_sample = [&]() -> QuaternionSample {
    const auto [near_b, angle] = short_arc(a.value, b.value);
    if (angle < linear_below_angle) return normalised(a.value * (1.0 - s) + near_b * s, near_b - a.value);
    const double inverse_sine = 1.0 / std::sin(angle);
    // d/ds of a sin((1−s)Ω)/sin Ω + b sin(sΩ)/sin Ω, per unit of t.
    const glm::dquat rate =
        (a.value * (-std::cos((1.0 - s) * angle)) + near_b * std::cos(s * angle)) * (angle * inverse_sine / h);
    return {slerp_shortest(a.value, b.value, s), rate};
  };
  if (interpolation_ == Interpolation::linear) return slerp_sample();
  const glm::dquat cubic = hermite_cubic(a, b, h, s);
  const double length = glm::length(cubic);
  if (!(length > 1e-12) || !std::isfinite(length)) return slerp_sample();
  return normalised(cubic, hermite_cubic_rate(a, b, h, s));
}

}  // namespace pace::anim
