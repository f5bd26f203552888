// The retime warp and the keying against closed forms (pace/export/retime_keys.h): a straight line
// x(τ) = τ² along a unit direction retimed to constant speed has w(t) = √(2t) on [0, 2] (s = τ², so
// s(t) = 2t over 2 frames of length 4); the chain rule's tangents c'(w(t)) · w'(t) are worked by
// hand for c(τ) = (3τ, τ², 1).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include <glm/glm.hpp>

#include "gltf_reading.h"
#include "pace/export/retime_keys.h"

namespace {

using Catch::Matchers::WithinAbs;
using pace::anim::Side;
using pace::exporter::ChannelFunction;
using pace::exporter::KeyTime;
using pace::exporter::RetimeWarp;

const glm::dvec3 direction = glm::normalize(glm::dvec3(1, 2, 2));

RetimeWarp quadratic_line_warp() {
  pace::anim::Trajectory line;
  line.position = [](double tau) { return direction * tau * tau; };
  line.velocity = [](double tau) { return direction * 2.0 * tau; };
  line.breaks = {0, 2};
  return RetimeWarp(pace::anim::TimeWarp(line, pace::anim::DistanceTiming::constant_speed({0, 2})));
}

// c(τ) = (3τ, τ², 1), c'(τ) = (3, 2τ, 0).
ChannelFunction hand_worked_channel() {
  ChannelFunction channel;
  channel.sample = [](double tau, Side, std::span<double> value, std::span<double> rate) {
    value[0] = 3 * tau, value[1] = tau * tau, value[2] = 1;
    rate[0] = 3, rate[1] = 2 * tau, rate[2] = 0;
  };
  return channel;
}

}  // namespace

TEST_CASE("retime warp: constant speed on x = τ² is w(t) = √(2t), w'(t) = 1/√(2t)") {
  const RetimeWarp warp = quadratic_line_warp();
  CHECK_THAT(warp.warp().length(), WithinAbs(4.0, 1e-9));
  for (const double t : {0.125, 0.5, 0.8, 1.28, 1.62, 1.9}) {
    INFO("t = " << t);
    CHECK_THAT(warp.value(t), WithinAbs(std::sqrt(2 * t), 1e-7));
    CHECK_THAT(warp.rate(t, Side::right), WithinAbs(1 / std::sqrt(2 * t), 1e-5));
    CHECK_THAT(warp.first_time_reaching(std::sqrt(2 * t)), WithinAbs(t, 1e-7));
  }
  // The ends, and the identity outside [0, 2].
  CHECK(warp.value(0) == 0);
  CHECK(warp.value(2) == 2);
  CHECK(warp.value(-1.5) == -1.5);
  CHECK(warp.value(3.25) == 3.25);
  CHECK(warp.rate(2, Side::right) == 1);
  CHECK(warp.rate(-1, Side::left) == 1);
  CHECK_THAT(warp.rate(2, Side::left), WithinAbs(0.5, 1e-5));
}

TEST_CASE("retime keys: values c(w(t)) and tangents c'(w(t)) · w'(t), worked by hand") {
  const RetimeWarp warp = quadratic_line_warp();
  // t = 0.5: τ = 1, c = (3, 1, 1), c' = (3, 2, 0), w' = 1; t = 1.28: τ = 1.6, c = (4.8, 2.56, 1),
  // c' = (3, 3.2, 0), w' = 1/1.6 = 0.625, so the tangent is (1.875, 2, 0).
  const std::vector<KeyTime> times{{0.5, warp.value(0.5)}, {1.28, warp.value(1.28)}};
  const pace::exporter::KeyTrack keys = pace::exporter::retime_smooth(hand_worked_channel(), warp, times);
  const std::vector<double> values{3, 1, 1, 4.8, 2.56, 1}, tangents{3, 2, 0, 1.875, 2, 0};
  REQUIRE(keys.values.size() == 6);
  for (std::size_t i = 0; i < 6; ++i) {
    INFO("number " << i);
    CHECK_THAT(keys.values[i], WithinAbs(values[i], 1e-6));
    CHECK_THAT(keys.in_tangents[i], WithinAbs(tangents[i], 1e-5));
    CHECK_THAT(keys.out_tangents[i], WithinAbs(tangents[i], 1e-5));
  }
}

TEST_CASE("retime keys: every whole frame, the ends, and each kink at the time the warp reaches it") {
  const RetimeWarp warp = quadratic_line_warp();
  // Keys of the channel at τ = -1, 1 and 3: frames -1 … 3, and the kink at τ = 1 lands at t = 1/2
  // (√(2t) = 1), shown exactly at τ = 1 so that its tangents are the limits from either side.
  const std::vector<double> kinks{-1, 1, 3};
  const std::vector<KeyTime> times = pace::exporter::retimed_key_times(warp, kinks, -1, 3, 1);
  REQUIRE(times.size() == 6);
  const std::vector<double> t{-1, 0, 0.5, 1, 2, 3};
  for (std::size_t i = 0; i < t.size(); ++i) CHECK_THAT(times[i].t, WithinAbs(t[i], 1e-7));
  CHECK(times[2].tau == 1);
  CHECK(times[0].tau == -1);  // outside [0, 2] the warp is the identity
  CHECK(times[5].tau == 3);
  CHECK_THAT(times[3].tau, WithinAbs(std::sqrt(2.0), 1e-7));
}

TEST_CASE("key times: frame n is stored at the largest 32-bit float at or below n / fps, and stays there") {
  for (const double fps : {24.0, 30.0, 25.0, 24000.0 / 1001, 60.0}) {
    for (int n = -48; n <= 4800; ++n) {
      INFO("frame " << n << " at " << fps << " fps");
      const double exact = n / fps;
      const double stored = pace::exporter::key_seconds(n, fps);
      // At or below n / fps, and at or below frame n once multiplied back (pace's reader); the next
      // float up is past one of the two. For whole frame rates that is the float at or below n / fps.
      REQUIRE(stored <= exact);
      REQUIRE(stored * fps <= n);
      const double up = std::nextafter(static_cast<float>(stored), std::numeric_limits<float>::infinity());
      REQUIRE((up > exact || up * fps > n));
      if (fps == std::round(fps)) REQUIRE(pace::test::float_at_or_below(stored, exact));
      REQUIRE_THAT(pace::exporter::stored_frame_time(n, fps), WithinAbs(stored * fps, 1e-12 * (1 + std::abs(n))));
      REQUIRE(pace::exporter::key_seconds(pace::exporter::stored_frame_time(n, fps), fps) == stored);
      // A time already stored gives back its own float (pace retime stores, then writes).
      const double between = n + 0.37;
      REQUIRE(pace::exporter::key_seconds(pace::exporter::stored_frame_time(between, fps), fps) ==
              pace::exporter::key_seconds(between, fps));
    }
  }
}

TEST_CASE("retime keys: STEP keys move to the warped times and keep their values") {
  const RetimeWarp warp = quadratic_line_warp();
  const std::vector<double> key_times{0, 1, 1.8};
  const pace::exporter::KeyTrack keys = pace::exporter::retime_step(hand_worked_channel(), warp, key_times, 1);
  REQUIRE(keys.step);
  REQUIRE(keys.times.size() == 3);
  CHECK(keys.times[0] == 0);
  // At 1 fps a stored time is a float of frames, rounded down: within one ulp (1.2e-7 at 1.62) below.
  CHECK_THAT(keys.times[1], WithinAbs(0.5, 1e-7));   // √(2t) = 1
  CHECK_THAT(keys.times[2], WithinAbs(1.62, 2e-7));  // √(2t) = 1.8
  CHECK(keys.times[2] <= 1.62);
  CHECK_THAT(keys.values[6], WithinAbs(5.4, 1e-12));
  CHECK(keys.in_tangents.empty());
}

TEST_CASE("retime keys: a rotation stays in one hemisphere, its tangent changing sign with it") {
  const RetimeWarp warp = quadratic_line_warp();
  ChannelFunction spin;
  spin.width = 4;
  spin.path = pace::exporter::KeyedPath::rotation;
  // q(τ) = (0, 0, sin τ/2, cos τ/2), given with the sign flipped for τ > 1 (the same rotation).
  spin.sample = [](double tau, Side, std::span<double> value, std::span<double> rate) {
    const double sign = tau > 1 ? -1 : 1;
    value[0] = value[1] = rate[0] = rate[1] = 0;
    value[2] = sign * std::sin(tau / 2), value[3] = sign * std::cos(tau / 2);
    rate[2] = sign * std::cos(tau / 2) / 2, rate[3] = -sign * std::sin(tau / 2) / 2;
  };
  const std::vector<KeyTime> times{{0.5, 1.0}, {1.28, 1.6}};
  const pace::exporter::KeyTrack keys = pace::exporter::retime_smooth(spin, warp, times);
  CHECK_THAT(keys.values[6], WithinAbs(std::sin(0.8), 1e-12));  // flipped back
  CHECK_THAT(keys.values[7], WithinAbs(std::cos(0.8), 1e-12));
  CHECK_THAT(keys.out_tangents[6], WithinAbs(std::cos(0.8) / 2 * 0.625, 1e-5));
}

TEST_CASE("retime warp: at a kink of the path, w' = s'(t) / |x'| from each side") {
  // x(τ) = τ on [0, 1], then 3τ − 2 (speed 1, then 3): length 4, constant speed s(t) = 2t over
  // [0, 2]; the kink τ = 1 (s = 1) is reached at t = 1/2, where w' is 2 / 1 before and 2 / 3 after.
  const auto speed = [](double tau, Side side) { return tau < 1 || (tau == 1 && side == Side::left) ? 1.0 : 3.0; };
  pace::anim::Trajectory path;
  path.position = [](double tau) { return direction * (tau < 1 ? tau : 3 * tau - 2); };
  path.velocity = [&](double tau) { return direction * speed(tau, Side::right); };
  path.breaks = {0, 1, 2};
  const RetimeWarp warp(pace::anim::TimeWarp(path, pace::anim::DistanceTiming::constant_speed({0, 2})),
                        [&](double tau, Side side) { return direction * speed(tau, side); });
  CHECK_THAT(warp.first_time_reaching(1), WithinAbs(0.5, 1e-9));
  CHECK_THAT(warp.rate(0.5, 1.0, Side::left), WithinAbs(2.0, 1e-12));
  CHECK_THAT(warp.rate(0.5, 1.0, Side::right), WithinAbs(2.0 / 3, 1e-12));
  CHECK_THAT(warp.value(1.25), WithinAbs((2.5 + 2) / 3, 1e-8));  // s = 2.5 = 3τ − 2 ... τ = 1.5
}

TEST_CASE("retime keys: keys are added where a player's cubic strays from c(w(t)), until it follows") {
  // c(τ) = sin(5τ) through w(t) = √(2t): c(w(t)) = sin(5√(2t)), which one key per frame on [0, 2]
  // follows badly. The player's cubic (glTF's CUBICSPLINE, written out here) is checked against
  // that closed form on a fine grid.
  const RetimeWarp warp = quadratic_line_warp();
  ChannelFunction wave;
  wave.width = 1;
  wave.sample = [](double tau, Side, std::span<double> value, std::span<double> rate) {
    value[0] = std::sin(5 * tau);
    rate[0] = 5 * std::cos(5 * tau);
  };
  const std::vector<KeyTime> frames{{0.5, warp.value(0.5)}, {1.0, warp.value(1.0)}, {2.0, warp.value(2.0)}};
  const auto worst_error = [](const pace::exporter::KeyTrack& keys) {
    double worst = 0;
    for (std::size_t k = 0; k + 1 < keys.times.size(); ++k) {
      const double t0 = keys.times[k], h = keys.times[k + 1] - t0;
      for (int i = 0; i <= 64; ++i) {
        const double s = i / 64.0, s2 = s * s, s3 = s2 * s;
        const double cubic = (2 * s3 - 3 * s2 + 1) * keys.values[k] + (s3 - 2 * s2 + s) * h * keys.out_tangents[k] +
                             (3 * s2 - 2 * s3) * keys.values[k + 1] + (s3 - s2) * h * keys.in_tangents[k + 1];
        worst = std::max(worst, std::abs(cubic - std::sin(5 * std::sqrt(2 * (t0 + s * h)))));
      }
    }
    return worst;
  };
  const pace::exporter::KeyTrack asked = pace::exporter::retime_smooth(wave, warp, frames);
  CHECK(asked.times.size() == 3);
  CHECK(worst_error(asked) > 1e-2);

  pace::exporter::KeyRefinement refinement;
  refinement.tolerance = 1e-6;
  refinement.fps = 24;
  const pace::exporter::KeyTrack refined = pace::exporter::retime_smooth(wave, warp, frames, refinement);
  CHECK(refined.times.size() > 3);
  CHECK(worst_error(refined) < 1e-5);
  for (std::size_t k = 0; k < refined.times.size(); ++k) {
    INFO("key " << k);
    if (k > 0) CHECK(refined.times[k] > refined.times[k - 1]);
    // Every added time is one a file stores exactly (float seconds at 24 fps); the asked-for ones
    // are kept as they were given.
    const double t = refined.times[k];
    if (t != 0.5 && t != 1.0 && t != 2.0) CHECK(static_cast<double>(static_cast<float>(t / 24)) * 24 == t);
  }
}
