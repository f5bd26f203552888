#pragma once
// Keys of a channel played through a time warp (pace retime, docs/gltf-export.md "pace retime"):
// the channel c(τ) becomes c(w(t)), keyed as glTF CUBICSPLINE at every frame time and wherever w or
// c may kink, with the one-sided tangents of the chain rule c'(w(t)) · w'(t); a STEP channel stays
// STEP, its key at τ_k moving to the first time t where w(t) reaches τ_k.
//
// Times are in frames; tangents here are per frame (glTF's per second is fps times these).

#include <functional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "pace/anim/side.h"
#include "pace/anim/time_warp.h"
#include "pace/export/key_track.h"

namespace pace::exporter {

// w(t): the distance warp over its interval [A, B] (anim::TimeWarp, w(A) = A, w(B) = B), the
// identity outside it, so that keys before A and after B keep their times.
class RetimeWarp {
 public:
  // dx/dτ with its one-sided limit from `side` (where the trajectory's velocity jumps, at keys).
  using Velocity = std::function<glm::dvec3(double tau, anim::Side side)>;

  // Throws std::invalid_argument unless the warp's trajectory starts at A and ends at B, the
  // timing's own interval. With `velocity`, w'(t) = s'(t) / |x'(w(t))| from the side asked for,
  // exact on both sides of a kink (the arc-length table's own slope, used without it and where the
  // trajectory nearly stops, has one slope per node).
  explicit RetimeWarp(anim::TimeWarp warp, Velocity velocity = {});

  [[nodiscard]] double value(double t) const noexcept;
  // w'(t), the one-sided limit from `side` at A, B and the timing's kinks.
  [[nodiscard]] double rate(double t, anim::Side side) const noexcept { return rate(t, value(t), side); }
  // The same where w(t) is known to be `tau` (a kink's own time, which w(t) meets up to rounding),
  // so that the velocity's one-sided limit is taken at the kink itself.
  [[nodiscard]] double rate(double t, double tau, anim::Side side) const noexcept;
  // The earliest t with w(t) >= tau (to 1e-12 frames): where a key at original time tau lands.
  [[nodiscard]] double first_time_reaching(double tau) const noexcept;

  [[nodiscard]] double start() const noexcept { return start_; }
  [[nodiscard]] double end() const noexcept { return end_; }
  [[nodiscard]] const anim::TimeWarp& warp() const noexcept { return warp_; }

 private:
  anim::TimeWarp warp_;
  Velocity velocity_;
  double start_, end_;
  double slow_speed_;  // below this |x'| the table's slope is used (1e-6 of the mean speed)
};

// A channel as a function of the original time τ (frames): fills `value` and `rate` (d/dτ, the
// one-sided limit from `side`), `width` numbers each.
struct ChannelFunction {
  KeyedPath path = KeyedPath::translation;
  int width = 3;  // 3 translation / scale, 4 rotation (x, y, z, w), n weights
  std::function<void(double tau, anim::Side side, std::span<double> value, std::span<double> rate)> sample;
};

// Where a key goes (t) and which original time it shows (tau = w(t); at a warped kink, the kink's own
// time, so that its one-sided tangents are the limits from either side of it).
struct KeyTime {
  double t = 0;       // frames, as stored (stored_frame_time)
  double tau = 0;     // frames, original time
  bool kink = false;  // a warped kink (tau is then exactly the kink's time)
};

// Key times of a smooth channel keyed over [first_key, last_key] (frames): every whole frame of
// that span and of the warp's interval, those two intervals' ends, and the warped times of
// `kinks` (the channel's key times and the trajectory's, where c or w may kink), each as stored at
// `fps`; keys stored at the same time are one (a kink's, so that its tangents keep their sides).
std::vector<KeyTime> retimed_key_times(const RetimeWarp& warp, std::span<const double> kinks, double first_key,
                                       double last_key, double fps);

// Keys added between those asked for, where a player's cubic strays from c(w(t)): a segment whose
// cubic differs from c(w(t)) by more than `tolerance` (in the channel's own units, per component;
// rotations after normalising) at a quarter, half or three quarters of its span is split at its
// middle (as stored at `fps`), up to `max_splits` times over. Tolerance 0: no keys added.
struct KeyRefinement {
  double tolerance = 0;
  double fps = 24;
  int max_splits = 6;  // at most 64 keys in one asked-for segment
};

// c(w(t)) at `times`: values, and tangents c'(w(t)) · w'(t) from each side. Rotations stay in one
// hemisphere from key to key (each key's sign chosen nearest the previous one; a rotation and its
// tangent change sign together). With `refinement`, keys are added where the cubic strays.
KeyTrack retime_smooth(const ChannelFunction& channel, const RetimeWarp& warp, std::span<const KeyTime> times,
                       const KeyRefinement& refinement = {});

// A STEP channel's keys at original times `key_times`, moved to the first time the warp reaches
// each (as stored at `fps`); values as at the original key.
KeyTrack retime_step(const ChannelFunction& channel, const RetimeWarp& warp, std::span<const double> key_times,
                     double fps);

}  // namespace pace::exporter
