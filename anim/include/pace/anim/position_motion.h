#pragma once
// What a moving object holds: a path x(u), its arc-length table, and a distance timing, so that the
// position at time t is x(u(s(t))). Value type: copyable and movable (the table is re-used, not
// re-measured, on copy). Evaluation never throws and never returns NaN.

#include <cstddef>

#include <glm/vec3.hpp>

#include "pace/anim/arc_length.h"
#include "pace/anim/distance_timing.h"
#include "pace/anim/path.h"
#include "pace/anim/segment_range.h"

namespace pace::anim {

class PositionMotion {
 public:
  // Measures the path (throws std::invalid_argument if the options are invalid).
  PositionMotion(Path path, DistanceTiming timing, ArcLengthOptions options = {});

  // x(u(s(t))), t in frames.
  [[nodiscard]] glm::dvec3 position(double t) const noexcept { return path_.position(u_at_time(t)); }
  // dx/dt at t (scene units per frame) by the chain rule, x'(u) · du/ds · ds/dt, each factor exact:
  // the path's own derivative, the slope of the arc-length table's u(s) (the function u_at_time()
  // inverts with; within its tolerance of 1/|x'(u)|) and the timing's rate, with the one-sided
  // limit from `side` where the timing has a kink (its interval's ends). For a parametric timing,
  // x'(u) · du/dt. With newton_polish the polished u differs from the table's within its tolerance.
  [[nodiscard]] glm::dvec3 velocity(double t, Side side) const noexcept;
  // u(s(t)); for a parametric timing, u linear in t from u_begin to u_end.
  [[nodiscard]] double u_at_time(double t) const noexcept;
  // s(t) in scene units, in [0, length()]; for a parametric timing, s(u(t)).
  [[nodiscard]] double s_at_time(double t) const noexcept;

  [[nodiscard]] double length() const noexcept { return table_.length(); }
  [[nodiscard]] const Path& path() const noexcept { return path_; }
  [[nodiscard]] const ArcLengthTable& arc_length() const noexcept { return table_; }
  [[nodiscard]] const DistanceTiming& timing() const noexcept { return timing_; }

  // Retiming keeps the table: the positions visited stay the same, only when changes.
  void set_timing(DistanceTiming timing) noexcept { timing_ = std::move(timing); }
  // Moves a path point and re-measures only the segments it changed (Path::set_point's range).
  SegmentRange set_point(std::size_t i, glm::dvec3 p);

 private:
  Path path_;
  ArcLengthTable table_;
  DistanceTiming timing_;
};

}  // namespace pace::anim
