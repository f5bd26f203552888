#pragma once
// A space curve x(u) = (X(u), Y(u), Z(u)): three scalar curves sharing one parameter u.
#include <array>
#include <cstddef>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>

#include "pace/anim/bspline.h"
#include "pace/anim/curve.h"
#include "pace/anim/segment_range.h"

namespace pace::anim {

struct PathSample {
  glm::dvec3 position;
  glm::dvec3 derivative;  // dx/du
};

class Path {
 public:
  // Each factory throws std::invalid_argument naming the point (or tangent, or parameter) for
  // non-finite coordinates, parameters that do not strictly increase, mismatched sizes, or fewer
  // than 2 points. params default to u = 0, 1, 2, ...
  // Interpolates the points; Catmull-Rom tangents (one-sided at the ends), C1.
  static Path catmull_rom(std::vector<glm::dvec3> points, std::vector<double> params = {});
  // Interpolates the points with the given tangents dx/du at them, C1.
  static Path hermite(std::vector<glm::dvec3> points, std::vector<glm::dvec3> tangents,
                      std::vector<double> params = {});
  // Clamped uniform cubic B-spline, C2: passes through the first and last control point and is
  // pulled towards (not through) the others. Needs >= 4 control points; u in [0, n - 3].
  static Path bspline(std::vector<glm::dvec3> control_points);

  std::size_t segment_count() const noexcept;
  double segment_start(std::size_t i) const noexcept;  // u at the start of segment i
  double segment_end(std::size_t i) const noexcept;
  double u_begin() const noexcept;
  double u_end() const noexcept;
  std::size_t segment_at(double u) const noexcept;  // clamped to [0, segment_count() - 1]
  std::size_t point_count() const noexcept;         // points, or control points of a B-spline
  glm::dvec3 point(std::size_t i) const noexcept;
  bool is_bspline() const noexcept;

  // u is clamped to [u_begin, u_end] (NaN reads as u_begin); derivatives at the ends are
  // one-sided. Never throws.
  glm::dvec3 position(double u) const noexcept;
  glm::dvec3 derivative(double u) const noexcept;         // dx/du
  glm::dvec3 second_derivative(double u) const noexcept;  // d^2x/du^2
  PathSample evaluate(double u) const noexcept;

  // Moves point (or control point) i; returns the segments whose shape changed. Throws
  // std::invalid_argument naming the point if it does not exist or a coordinate is not finite.
  SegmentRange set_point(std::size_t i, glm::dvec3 p);

 private:
  using CurveAxes = std::array<Curve, 3>;
  using BSplineAxes = std::array<BSpline, 3>;
  explicit Path(CurveAxes axes);
  explicit Path(BSplineAxes axes);
  double clamp_u(double u) const noexcept;

  std::variant<CurveAxes, BSplineAxes> axes_;
};

}  // namespace pace::anim
