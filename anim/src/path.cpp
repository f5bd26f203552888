#include "pace/anim/path.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "knot_checks.h"
#include "number_text.h"

namespace pace::anim {
namespace {

using detail::number_text;

std::string label(const char* what, std::size_t i) { return std::string(what) + " " + std::to_string(i); }

// Coordinates and parameters within ±max_magnitude and parameters at least min_knot_spacing apart,
// as for curves (pace/anim/knot.h): differences, slopes and dx/du then cannot overflow.
void require_finite(const char* what, std::size_t i, const glm::dvec3& p) {
  for (int axis = 0; axis < 3; ++axis) {
    detail::require_magnitude(label(what, i), std::string("coordinate ") + "xyz"[axis], p[axis]);
  }
}

void require_at_least(std::size_t needed, std::size_t count, const char* kind) {
  if (count < needed)
    throw std::invalid_argument(std::string("a ") + kind + " path needs at least " + std::to_string(needed) +
                                " points, got " + std::to_string(count));
}

// params given: one per point, finite, strictly increasing; none given: 0, 1, 2, ...
std::vector<double> checked_params(std::vector<double> params, std::size_t point_count) {
  if (params.empty()) {
    params.resize(point_count);
    for (std::size_t i = 0; i < point_count; ++i) params[i] = static_cast<double>(i);
    return params;
  }
  if (params.size() != point_count)
    throw std::invalid_argument(std::to_string(point_count) + " points but " + std::to_string(params.size()) +
                                " parameters");
  for (std::size_t i = 0; i < params.size(); ++i) {
    detail::require_magnitude(label("point", i), "parameter", params[i]);
    if (i > 0 && !(params[i] > params[i - 1]))
      throw std::invalid_argument(label("point", i) + ": parameter " + number_text(params[i]) + " is not after point " +
                                  std::to_string(i - 1) + "'s parameter " + number_text(params[i - 1]));
    if (i > 0 && params[i] - params[i - 1] < min_knot_spacing)
      throw std::invalid_argument(label("point", i) + ": parameter " + number_text(params[i]) + " is less than " +
                                  number_text(min_knot_spacing) + " after point " + std::to_string(i - 1) + "'s");
  }
  return params;
}

Curve axis_curve(const std::vector<glm::dvec3>& points, const std::vector<glm::dvec3>* tangents,
                 const std::vector<double>& params, int axis) {
  std::vector<Knot> knots(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    knots[i].time = params[i];
    knots[i].value = points[i][axis];
    if (tangents) {
      knots[i].rule = SlopeRule::user;
      knots[i].in_slope = (*tangents)[i][axis];
      knots[i].out_slope = (*tangents)[i][axis];
    }
  }
  return Curve(std::move(knots));
}

SegmentRange merge(SegmentRange a, SegmentRange b) noexcept {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.first, b.first), std::max(a.last, b.last)};
}

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace

Path::Path(CurveAxes axes) : axes_(std::move(axes)) {}
Path::Path(BSplineAxes axes) : axes_(std::move(axes)) {}

Path Path::catmull_rom(std::vector<glm::dvec3> points, std::vector<double> params) {
  require_at_least(2, points.size(), "Catmull-Rom");
  for (std::size_t i = 0; i < points.size(); ++i) require_finite("point", i, points[i]);
  params = checked_params(std::move(params), points.size());
  return Path(CurveAxes{axis_curve(points, nullptr, params, 0), axis_curve(points, nullptr, params, 1),
                        axis_curve(points, nullptr, params, 2)});
}

Path Path::hermite(std::vector<glm::dvec3> points, std::vector<glm::dvec3> tangents, std::vector<double> params) {
  require_at_least(2, points.size(), "Hermite");
  if (tangents.size() != points.size())
    throw std::invalid_argument(std::to_string(points.size()) + " points but " + std::to_string(tangents.size()) +
                                " tangents");
  for (std::size_t i = 0; i < points.size(); ++i) {
    require_finite("point", i, points[i]);
    require_finite("tangent", i, tangents[i]);
  }
  params = checked_params(std::move(params), points.size());
  return Path(CurveAxes{axis_curve(points, &tangents, params, 0), axis_curve(points, &tangents, params, 1),
                        axis_curve(points, &tangents, params, 2)});
}

Path Path::bspline(std::vector<glm::dvec3> control_points) {
  require_at_least(4, control_points.size(), "B-spline");
  std::array<std::vector<double>, 3> values;
  for (std::size_t i = 0; i < control_points.size(); ++i) {
    require_finite("point", i, control_points[i]);
    for (int axis = 0; axis < 3; ++axis) values[axis].push_back(control_points[i][axis]);
  }
  return Path(BSplineAxes{BSpline(std::move(values[0])), BSpline(std::move(values[1])), BSpline(std::move(values[2]))});
}

std::size_t Path::segment_count() const noexcept {
  return std::visit([](const auto& axes) { return axes[0].segment_count(); }, axes_);
}

std::size_t Path::point_count() const noexcept {
  return std::visit(Overloaded{[](const CurveAxes& axes) { return axes[0].size(); },
                               [](const BSplineAxes& axes) { return axes[0].control_count(); }},
                    axes_);
}

glm::dvec3 Path::point(std::size_t i) const noexcept {
  return std::visit(Overloaded{[i](const CurveAxes& axes) {
                                 return glm::dvec3(axes[0].knots()[i].value, axes[1].knots()[i].value,
                                                   axes[2].knots()[i].value);
                               },
                               [i](const BSplineAxes& axes) {
                                 return glm::dvec3(axes[0].control_values()[i], axes[1].control_values()[i],
                                                   axes[2].control_values()[i]);
                               }},
                    axes_);
}

bool Path::is_bspline() const noexcept { return std::holds_alternative<BSplineAxes>(axes_); }

double Path::segment_start(std::size_t i) const noexcept {
  return std::visit(Overloaded{[i](const CurveAxes& axes) { return axes[0].knots()[i].time; },
                               [i](const BSplineAxes&) { return static_cast<double>(i); }},
                    axes_);
}

double Path::segment_end(std::size_t i) const noexcept { return segment_start(i + 1); }
double Path::u_begin() const noexcept { return segment_start(0); }
double Path::u_end() const noexcept { return segment_start(segment_count()); }

double Path::clamp_u(double u) const noexcept {
  if (std::isnan(u)) return u_begin();
  return std::clamp(u, u_begin(), u_end());
}

std::size_t Path::segment_at(double u) const noexcept {
  return std::visit([u](const auto& axes) { return axes[0].segment_at(u); }, axes_);
}

PathSample Path::evaluate(double u) const noexcept {
  u = clamp_u(u);
  const std::size_t segment = segment_at(u);
  PathSample sample{};
  std::visit(
      [&](const auto& axes) {
        for (int axis = 0; axis < 3; ++axis) {
          const auto s = axes[axis].evaluate_segment(segment, u);
          sample.position[axis] = s.value;
          if constexpr (std::is_same_v<decltype(s), const CurveSample>)
            sample.derivative[axis] = s.slope;
          else
            sample.derivative[axis] = s.first;
        }
      },
      axes_);
  return sample;
}

glm::dvec3 Path::position(double u) const noexcept { return evaluate(u).position; }
glm::dvec3 Path::derivative(double u) const noexcept { return evaluate(u).derivative; }

glm::dvec3 Path::second_derivative(double u) const noexcept {
  u = clamp_u(u);
  const std::size_t segment = segment_at(u);
  glm::dvec3 result{};
  std::visit(Overloaded{[&](const CurveAxes& axes) {
                          for (int axis = 0; axis < 3; ++axis)
                            result[axis] = axes[axis].segment_second_derivative(segment, u);
                        },
                        [&](const BSplineAxes& axes) {
                          for (int axis = 0; axis < 3; ++axis)
                            result[axis] = axes[axis].evaluate_segment(segment, u).second;
                        }},
             axes_);
  return result;
}

SegmentRange Path::set_point(std::size_t i, glm::dvec3 p) {
  if (i >= point_count())
    throw std::invalid_argument(label("point", i) + " does not exist: the path has " + std::to_string(point_count()) +
                                " points");
  require_finite("point", i, p);
  return std::visit(Overloaded{[&](CurveAxes& axes) {
                                 SegmentRange changed = SegmentRange::none();
                                 for (int axis = 0; axis < 3; ++axis)
                                   changed = merge(changed, axes[axis].set_value(i, p[axis]));
                                 return changed;
                               },
                               [&](BSplineAxes& axes) {
                                 SegmentRange changed = SegmentRange::none();
                                 for (int axis = 0; axis < 3; ++axis)
                                   changed = merge(changed, axes[axis].set_control_value(i, p[axis]));
                                 return changed;
                               }},
                    axes_);
}

}  // namespace pace::anim
