#pragma once
// Timing by distance: how far along a path an object is at time t, s(t), as a progress fraction.
// Each timing runs over an interval of frames [start, end] supplied by the caller (the scene layer
// defaults it to the scene's frame range) and is clamped outside it. Evaluation never throws and
// never returns NaN.
//
// Kinds (normalised time x = (t − start) / (end − start), clamped to [0, 1]):
//  - constant_speed:    progress = x
//  - sine_ease:         progress = (1 − cos(π x)) / 2
//  - acceleration_ease: constant acceleration over [0, k1], constant speed v0 = 2 / (1 + k2 − k1)
//                       over [k1, k2], constant deceleration over [k2, 1] (Parent, Computer
//                       Animation §3.2)
//  - distance_curve:    knots (time in frames, distance) that never decrease, interpolated with
//                       monotone (Fritsch–Carlson) slopes so the curve cannot overshoot
//  - parametric:        the naive mapping, u linear in time from the path's first knot to its last;
//                       progress is then the fraction of the parameter range, not of the length

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "pace/anim/curve.h"
#include "pace/anim/side.h"

namespace pace::anim {

// Frames [start, end]; end == start is a jump at start.
struct FrameInterval {
  double start = 0.0;  // t in frames
  double end = 1.0;    // t in frames

  // Throws std::invalid_argument if a bound is not finite or end < start.
  void validate() const;
};

enum class DistanceTimingKind { constant_speed, sine_ease, acceleration_ease, distance_curve, parametric };

// The kinds' names, in the enum's order: the one vocabulary of scene files, the command line
// (`pace speed --compare-timing`) and pace's output. A scene file writes the two eases as
// {"type": "ease-in-out", "ease": "sine" | "constant-acceleration"}.
inline constexpr std::array<std::string_view, 5> distance_timing_kind_names{
    "constant-speed", "sine", "constant-acceleration", "distance-time", "parametric"};
// The word that groups the two eases (scene files' "type", `pace retime --timing`).
inline constexpr std::string_view ease_in_out_name = "ease-in-out";
// The timing "type" words of scene files, `pace retime --timing` and the Python module, in this
// order: the kinds' names with the two eases grouped under ease_in_out_name...
inline constexpr std::array<std::string_view, 4> timing_type_names{
    distance_timing_kind_names[static_cast<std::size_t>(DistanceTimingKind::constant_speed)], ease_in_out_name,
    distance_timing_kind_names[static_cast<std::size_t>(DistanceTimingKind::distance_curve)],
    distance_timing_kind_names[static_cast<std::size_t>(DistanceTimingKind::parametric)]};
// ...and ease-in-out's "ease" words (the first is the default).
inline constexpr std::array<std::string_view, 2> ease_names{
    distance_timing_kind_names[static_cast<std::size_t>(DistanceTimingKind::sine_ease)],
    distance_timing_kind_names[static_cast<std::size_t>(DistanceTimingKind::acceleration_ease)]};
[[nodiscard]] std::string_view distance_timing_kind_name(DistanceTimingKind kind) noexcept;
// The kind of one of those names; nullopt for any other text.
[[nodiscard]] std::optional<DistanceTimingKind> distance_timing_kind_from_name(std::string_view name) noexcept;

// The constant-acceleration ease's default fractions of its interval spent speeding up and
// slowing down: a quarter each (k1 = 0.25, k2 = 0.75).
inline constexpr double default_ease_fraction = 0.25;

// How distance-time knots give distance.
enum class DistanceUnit {
  fraction_of_length,  // 0 at the path start, 1 at its end
  absolute,            // scene units along the path (clamped to the path length)
};

struct DistanceKnot {
  double time = 0.0;      // t in frames
  double distance = 0.0;  // fraction of the length or scene units, see DistanceUnit
};

// The constant-acceleration ease's normalised distance at normalised time x in [0, 1]
// (ease_in_end = k1, ease_out_start = k2, 0 <= k1 <= k2 <= 1; not validated here).
double acceleration_ease_progress(double x, double ease_in_end, double ease_out_start) noexcept;
// The sine ease's normalised distance (1 − cos(π x)) / 2.
double sine_ease_progress(double x) noexcept;

class DistanceTiming {
 public:
  // Constant speed over [0, 1] frames.
  DistanceTiming() = default;

  // Each factory throws std::invalid_argument naming what is wrong.
  static DistanceTiming constant_speed(FrameInterval frames);
  static DistanceTiming sine_ease(FrameInterval frames);
  // ease_in_end k1 and ease_out_start k2 are fractions of the interval, 0 <= k1 <= k2 <= 1.
  static DistanceTiming acceleration_ease(FrameInterval frames, double ease_in_end = default_ease_fraction,
                                          double ease_out_start = 1.0 - default_ease_fraction);
  // Knots with strictly increasing times and non-decreasing, non-negative distances (fractions at
  // most 1). Its interval is its first and last knot times; one knot holds still.
  static DistanceTiming distance_curve(const std::vector<DistanceKnot>& knots,
                                       DistanceUnit unit = DistanceUnit::fraction_of_length);
  static DistanceTiming parametric(FrameInterval frames);

  // Progress in [0, 1] at time t (frames): the fraction of path_length covered, or for
  // parametric() the fraction of the parameter range. path_length (scene units) is used only by
  // absolute distance curves; a zero length gives progress 0 there.
  [[nodiscard]] double progress(double t, double path_length) const noexcept;
  // d progress / dt at t (per frame), exact: the derivative of progress(), with the one-sided limit
  // from `side` at the interval's ends (outside it progress is held, so the rate there is 0). A
  // zero-length interval (a jump) has no finite rate and gives 0.
  [[nodiscard]] double progress_rate(double t, double path_length, Side side) const noexcept;

  [[nodiscard]] DistanceTimingKind kind() const noexcept { return kind_; }
  [[nodiscard]] bool is_parametric() const noexcept { return kind_ == DistanceTimingKind::parametric; }
  [[nodiscard]] FrameInterval frames() const noexcept { return frames_; }
  [[nodiscard]] double ease_in_end() const noexcept { return ease_in_end_; }
  [[nodiscard]] double ease_out_start() const noexcept { return ease_out_start_; }
  [[nodiscard]] DistanceUnit unit() const noexcept { return unit_; }
  // The distance-time curve (time in frames → distance), or nullptr for the other kinds.
  [[nodiscard]] const Curve* distance_curve() const noexcept { return curve_ ? &*curve_ : nullptr; }

 private:
  [[nodiscard]] double normalised_time(double t) const noexcept;

  DistanceTimingKind kind_ = DistanceTimingKind::constant_speed;
  FrameInterval frames_{};
  double inverse_duration_ = 1.0;  // 1 / (end − start), 0 for a jump
  double ease_in_end_ = 0.0;
  double ease_out_start_ = 1.0;
  DistanceUnit unit_ = DistanceUnit::fraction_of_length;
  std::optional<Curve> curve_;
};

}  // namespace pace::anim
