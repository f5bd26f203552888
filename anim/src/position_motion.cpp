#include "pace/anim/position_motion.h"

#include "pace/anim/path_arc_length.h"

namespace pace::anim {

PositionMotion::PositionMotion(Path path, DistanceTiming timing, ArcLengthOptions options)
    : path_(std::move(path)), table_(measure_arc_length(path_, options)), timing_(std::move(timing)) {}

double PositionMotion::u_at_time(double t) const noexcept {
  const double progress = timing_.progress(t, table_.length());
  if (timing_.is_parametric()) return table_.u_begin() + progress * (table_.u_end() - table_.u_begin());
  const double s = progress * table_.length();
  const double u = table_.parameter_at_length(s);
  return table_.options().newton_polish ? polish_parameter(table_, path_, s, u) : u;
}

glm::dvec3 PositionMotion::velocity(double t, Side side) const noexcept {
  const double length = table_.length();
  const double progress_rate = timing_.progress_rate(t, length, side);  // per frame
  if (progress_rate == 0.0) return glm::dvec3(0.0);
  const glm::dvec3 tangent = path_.derivative(u_at_time(t));  // dx/du
  if (timing_.is_parametric()) return tangent * (progress_rate * (table_.u_end() - table_.u_begin()));
  // s never decreases with t, so the same side in s.
  const double s = timing_.progress(t, length) * length;
  return tangent * (table_.parameter_slope_at_length(s, side) * progress_rate * length);
}

double PositionMotion::s_at_time(double t) const noexcept {
  const double progress = timing_.progress(t, table_.length());
  if (timing_.is_parametric())
    return table_.length_at_parameter(table_.u_begin() + progress * (table_.u_end() - table_.u_begin()));
  return progress * table_.length();
}

SegmentRange PositionMotion::set_point(std::size_t i, glm::dvec3 p) {
  const SegmentRange changed = path_.set_point(i, p);
  remeasure_arc_length(table_, path_, changed);
  return changed;
}

}  // namespace pace::anim
