#include "pace/anim/path_arc_length.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "pace/anim/gauss_legendre.h"

namespace pace::anim {

MeasuredCurve measured_curve(const Path& path) {
  return {[&path](double u) { return path.position(u); }, [&path](double u) { return path.derivative(u); }};
}

std::vector<double> segment_boundaries(const Path& path) {
  std::vector<double> boundaries;
  boundaries.reserve(path.segment_count() + 1);
  for (std::size_t i = 0; i < path.segment_count(); ++i) boundaries.push_back(path.segment_start(i));
  boundaries.push_back(path.segment_end(path.segment_count() - 1));
  return boundaries;
}

ArcLengthTable measure_arc_length(const Path& path, ArcLengthOptions options) {
  return ArcLengthTable(measured_curve(path), segment_boundaries(path), options);
}

void remeasure_arc_length(ArcLengthTable& table, const Path& path, SegmentRange changed) {
  if (changed.empty()) return;
  table.remeasure(measured_curve(path), changed.first, std::min(changed.last, table.segment_count() - 1));
}

double polish_parameter(const ArcLengthTable& table, const Path& path, double s, double u) noexcept {
  const std::span<const ArcLengthTable::Node> nodes = table.nodes();
  if (nodes.size() < 2 || !std::isfinite(u) || !std::isfinite(s)) return u;
  const auto after =
      std::upper_bound(nodes.begin(), nodes.end(), u,
                       [](double value, const ArcLengthTable::Node& node) { return value < node.parameter; });
  const auto k = static_cast<std::size_t>(
      std::clamp<std::ptrdiff_t>(after - nodes.begin() - 1, 0, static_cast<std::ptrdiff_t>(nodes.size()) - 2));
  auto speed = [&path](double v) { return glm::length(path.derivative(v)); };
  const double length_at_u = nodes[k].length + integrate_gauss_legendre<5>(speed, nodes[k].parameter, u);
  const double speed_at_u = speed(u);
  if (!(speed_at_u > 0.0)) return u;  // a cusp: no better step than staying
  const double polished = u - (length_at_u - s) / speed_at_u;
  return std::clamp(polished, table.u_begin(), table.u_end());
}

}  // namespace pace::anim
