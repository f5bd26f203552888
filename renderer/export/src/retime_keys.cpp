#include "pace/export/retime_keys.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <glm/geometric.hpp>

namespace pace::render {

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

double stored_frame_time(double t, double fps) noexcept {
  return static_cast<double>(static_cast<float>(t / fps)) * fps;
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

RetimedKeys retime_smooth(const ChannelFunction& channel, const RetimeWarp& warp, std::span<const KeyTime> times) {
  const auto width = static_cast<std::size_t>(channel.width);
  RetimedKeys keys;
  keys.width = channel.width;
  std::vector<double> value(width), left_rate(width), right_rate(width), ignored(width);
  for (const KeyTime& key : times) {
    keys.times.push_back(key.t);
    channel.sample(key.tau, anim::Side::left, ignored, left_rate);
    channel.sample(key.tau, anim::Side::right, value, right_rate);
    const double w_left = warp.rate(key.t, key.tau, anim::Side::left);
    const double w_right = warp.rate(key.t, key.tau, anim::Side::right);
    double sign = 1.0;
    if (channel.rotation && !keys.values.empty()) {
      double dot = 0;
      for (std::size_t c = 0; c < width; ++c) dot += value[c] * keys.values[keys.values.size() - width + c];
      if (dot < 0) sign = -1.0;
    }
    for (std::size_t c = 0; c < width; ++c) {
      keys.values.push_back(sign * value[c]);
      keys.in_tangents.push_back(sign * left_rate[c] * w_left);
      keys.out_tangents.push_back(sign * right_rate[c] * w_right);
    }
  }
  return keys;
}

RetimedKeys retime_step(const ChannelFunction& channel, const RetimeWarp& warp, std::span<const double> key_times,
                        double fps) {
  const auto width = static_cast<std::size_t>(channel.width);
  RetimedKeys keys;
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

}  // namespace pace::render
