#include "pace/export/retime_keys.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <glm/geometric.hpp>

#include "pace/anim/hermite.h"

namespace pace::exporter {

RetimeWarp::RetimeWarp(anim::TimeWarp warp, Velocity velocity)
    : warp_(std::move(warp)),
      velocity_(std::move(velocity)),
      start_(warp_.timing().frames().start),
      end_(warp_.timing().frames().end),
      slow_speed_(1e-6 * warp_.length() / (end_ - start_)) {
  if (warp_.original_start() != start_ || warp_.original_end() != end_ || !(end_ > start_))
    throw std::invalid_argument("retime warp: the timing must span the trajectory's interval, which must not be empty");
}

double RetimeWarp::value(double t) const noexcept {
  if (t <= start_ || t >= end_ || std::isnan(t)) return t;
  return warp_.warp(t);
}

double RetimeWarp::rate(double t, double tau, anim::Side side) const noexcept {
  const bool left = side == anim::Side::left;
  if (t < start_ || t > end_ || (t == start_ && left) || (t == end_ && !left)) return 1.0;
  if (velocity_ && !warp_.timing().is_parametric()) {
    const double speed = glm::length(velocity_(tau, side));
    if (speed > slow_speed_) {
      // s'(t): the timing's rate of progress along the whole length.
      const double length = warp_.length();
      return warp_.timing().progress_rate(t, length, side) * length / speed;
    }
  }
  return warp_.warp_rate(t, side);
}

double RetimeWarp::first_time_reaching(double tau) const noexcept {
  if (!(tau > start_) || tau > end_) return tau;
  // w is continuous and non-decreasing on [A, B]: bisection keeps w(low) < tau <= w(high).
  double low = start_, high = end_;
  while (high - low > 1e-12 * std::max(1.0, std::abs(high))) {
    const double middle = 0.5 * (low + high);
    if (middle <= low || middle >= high) break;
    (warp_.warp(middle) >= tau ? high : low) = middle;
  }
  return high;
}

std::vector<KeyTime> retimed_key_times(const RetimeWarp& warp, std::span<const double> kinks, double first_key,
                                       double last_key, double fps) {
  const double from = std::min(first_key, warp.start()), to = std::max(last_key, warp.end());
  std::vector<KeyTime> times;
  const auto add = [&](double t, bool kink, double tau) {
    const double stored = stored_frame_time(t, fps);
    times.push_back({stored, kink ? tau : warp.value(stored), kink});
  };
  for (double n = std::ceil(from); n <= to; n += 1) add(n, false, 0);
  add(from, false, 0);
  add(to, false, 0);
  for (const double tau : kinks) {
    if (tau >= from && tau <= to) add(warp.first_time_reaching(tau), true, tau);
  }
  std::stable_sort(times.begin(), times.end(), [](const KeyTime& a, const KeyTime& b) { return a.t < b.t; });
  // One key per stored time (a file's key times must increase): a kink's, when one lands there.
  // Keys an ulp apart stay apart; a player's cubic over so short a segment is as well defined.
  std::vector<KeyTime> merged;
  for (const KeyTime& key : times) {
    if (!merged.empty() && !(key.t > merged.back().t)) {
      if (key.kink && !merged.back().kink) merged.back() = key;
      continue;
    }
    merged.push_back(key);
  }
  return merged;
}

namespace {

// One key of c(w(t)): its time, value and one-sided tangents, `width` numbers each.
struct SampledKey {
  double t = 0;
  std::vector<double> value, in_tangent, out_tangent;
};

class SmoothKeyer {
 public:
  SmoothKeyer(const ChannelFunction& channel, const RetimeWarp& warp, const KeyRefinement& refinement)
      : channel_(channel), warp_(warp), refinement_(refinement), width_(static_cast<std::size_t>(channel.width)) {}

  // The key at `key`, its rotation sign chosen nearest `previous` (if any).
  SampledKey sample(const KeyTime& key, const SampledKey* previous) const {
    SampledKey sampled{key.t, std::vector<double>(width_), std::vector<double>(width_), std::vector<double>(width_)};
    std::vector<double> ignored(width_), left_rate(width_), right_rate(width_);
    channel_.sample(key.tau, anim::Side::left, ignored, left_rate);
    channel_.sample(key.tau, anim::Side::right, sampled.value, right_rate);
    const double w_left = warp_.rate(key.t, key.tau, anim::Side::left);
    const double w_right = warp_.rate(key.t, key.tau, anim::Side::right);
    double sign = 1.0;
    if (channel_.path == KeyedPath::rotation && previous != nullptr) {
      double dot = 0;
      for (std::size_t c = 0; c < width_; ++c) dot += sampled.value[c] * previous->value[c];
      if (dot < 0) sign = -1.0;
    }
    for (std::size_t c = 0; c < width_; ++c) {
      sampled.value[c] *= sign;
      sampled.in_tangent[c] = sign * left_rate[c] * w_left;
      sampled.out_tangent[c] = sign * right_rate[c] * w_right;
    }
    return sampled;
  }

  // Appends the keys strictly between a and b that the refinement asks for, in order.
  void refine(const SampledKey& a, const SampledKey& b, int splits_left, std::vector<SampledKey>& out) const {
    if (refinement_.tolerance <= 0 || splits_left <= 0 || !strays(a, b)) return;
    const double middle = stored_frame_time(0.5 * (a.t + b.t), refinement_.fps);
    if (!(middle > a.t && middle < b.t)) return;
    const SampledKey mid = sample({middle, warp_.value(middle), false}, &a);
    refine(a, mid, splits_left - 1, out);
    out.push_back(mid);
    refine(mid, b, splits_left - 1, out);
  }

 private:
  // Whether the cubic from a to b strays from c(w(t)) by more than the tolerance.
  bool strays(const SampledKey& a, const SampledKey& b) const {
    std::vector<double> truth(width_), ignored(width_), cubic(width_);
    for (const double fraction : {0.25, 0.5, 0.75}) {
      const double t = a.t + fraction * (b.t - a.t);
      channel_.sample(warp_.value(t), anim::Side::right, truth, ignored);
      double length = 0, dot = 0;
      for (std::size_t c = 0; c < width_; ++c) {
        // glTF's CUBICSPLINE between the two keys: a Hermite cubic in t, tangents per frame.
        cubic[c] = anim::hermite(t, a.t, b.t, a.value[c], a.out_tangent[c], b.value[c], b.in_tangent[c]).value;
        length += cubic[c] * cubic[c];
        dot += cubic[c] * truth[c];
      }
      // A player normalises rotations; q and −q are one rotation.
      const double scale = channel_.path == KeyedPath::rotation ? (dot < 0 ? -1.0 : 1.0) / std::sqrt(length) : 1.0;
      for (std::size_t c = 0; c < width_; ++c)
        if (!(std::abs(cubic[c] * scale - truth[c]) <= refinement_.tolerance)) return true;
    }
    return false;
  }

  const ChannelFunction& channel_;
  const RetimeWarp& warp_;
  const KeyRefinement& refinement_;
  std::size_t width_;
};

}  // namespace

KeyTrack retime_smooth(const ChannelFunction& channel, const RetimeWarp& warp, std::span<const KeyTime> times,
                       const KeyRefinement& refinement) {
  const SmoothKeyer keyer(channel, warp, refinement);
  std::vector<SampledKey> sampled;
  for (const KeyTime& key : times) {
    SampledKey next = keyer.sample(key, sampled.empty() ? nullptr : &sampled.back());
    if (!sampled.empty()) {
      const SampledKey previous = sampled.back();
      keyer.refine(previous, next, refinement.max_splits, sampled);
    }
    sampled.push_back(std::move(next));
  }
  KeyTrack keys;
  keys.path = channel.path;
  keys.width = channel.width;
  for (const SampledKey& key : sampled) {
    keys.times.push_back(key.t);
    keys.values.insert(keys.values.end(), key.value.begin(), key.value.end());
    keys.in_tangents.insert(keys.in_tangents.end(), key.in_tangent.begin(), key.in_tangent.end());
    keys.out_tangents.insert(keys.out_tangents.end(), key.out_tangent.begin(), key.out_tangent.end());
  }
  return keys;
}

KeyTrack retime_step(const ChannelFunction& channel, const RetimeWarp& warp, std::span<const double> key_times,
                     double fps) {
  const auto width = static_cast<std::size_t>(channel.width);
  KeyTrack keys;
  keys.path = channel.path;
  keys.width = channel.width;
  keys.step = true;
  std::vector<double> value(width), rate(width);
  for (const double tau : key_times) {
    const double t = stored_frame_time(warp.first_time_reaching(tau), fps);
    channel.sample(tau, anim::Side::right, value, rate);
    if (!keys.times.empty() && !(t > keys.times.back())) {
      // Two keys landing on one stored time: the later key is what shows from then on.
      keys.times.pop_back();
      keys.values.resize(keys.values.size() - width);
    }
    keys.times.push_back(t);
    keys.values.insert(keys.values.end(), value.begin(), value.end());
  }
  return keys;
}

}  // namespace pace::exporter
