#include "pace/anim/time_warp.h"

#include <memory>
#include <stdexcept>
#include <utility>

#include "pace/anim/path.h"

namespace pace::anim {
namespace {

ArcLengthTable measure_trajectory(const Trajectory& trajectory, const ArcLengthOptions& options) {
  if (trajectory.breaks.size() < 2)
    throw std::invalid_argument("trajectory: needs at least 2 break times (its start and end), got " +
                                std::to_string(trajectory.breaks.size()));
  if (!trajectory.velocity) throw std::invalid_argument("trajectory: no velocity function");
  if (options.method == ArcLengthMethod::chords && !trajectory.position)
    throw std::invalid_argument("trajectory: the chords method needs a position function");
  ArcLengthTable table(MeasuredCurve{trajectory.position, trajectory.velocity}, trajectory.breaks, options);
  if (!(table.length() > 0.0))
    throw std::invalid_argument("trajectory: it does not move (length 0), nothing to retime");
  return table;
}

}  // namespace

Trajectory trajectory_through_samples(std::vector<double> times, std::vector<glm::dvec3> positions) {
  auto path = std::make_shared<const Path>(Path::catmull_rom(std::move(positions), times));
  Trajectory trajectory;
  trajectory.position = [path](double tau) { return path->position(tau); };
  trajectory.velocity = [path](double tau) { return path->derivative(tau); };
  trajectory.breaks = std::move(times);
  return trajectory;
}

TimeWarp::TimeWarp(Trajectory trajectory, DistanceTiming timing, ArcLengthOptions options)
    : trajectory_(std::move(trajectory)),
      timing_(std::move(timing)),
      table_(measure_trajectory(trajectory_, options)) {}

double TimeWarp::distance(double t) const noexcept {
  const double progress = timing_.progress(t, table_.length());
  if (timing_.is_parametric()) return table_.length_at_parameter(warp(t));
  return progress * table_.length();
}

double TimeWarp::warp(double t) const noexcept {
  const double progress = timing_.progress(t, table_.length());
  if (timing_.is_parametric()) return table_.u_begin() + progress * (table_.u_end() - table_.u_begin());
  return table_.parameter_at_length(progress * table_.length());
}

double TimeWarp::warp_rate(double t, Side side) const noexcept {
  const double length = table_.length();
  const double progress_rate = timing_.progress_rate(t, length, side);  // per frame
  if (progress_rate == 0.0) return 0.0;
  if (timing_.is_parametric()) return progress_rate * (table_.u_end() - table_.u_begin());
  // s never decreases with t, so the same side in s.
  return table_.parameter_slope_at_length(timing_.progress(t, length) * length, side) * progress_rate * length;
}

}  // namespace pace::anim
