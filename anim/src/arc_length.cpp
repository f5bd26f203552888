#include "pace/anim/arc_length.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "pace/anim/gauss_legendre.h"

namespace pace::anim {

namespace {

// Cubic Hermite u(x) on one node interval, x in [0, 1] the normalised distance, h the interval's
// length in s, slopes in du/ds. Written as a polynomial in x for speed.
struct HermiteInterval {
  double u0, a1, a2, a3;

  HermiteInterval(double u_start, double u_end, double h, double start_slope, double end_slope) noexcept : u0(u_start) {
    const double rise = u_end - u_start;
    a1 = h * start_slope;
    a2 = 3.0 * rise - h * (2.0 * start_slope + end_slope);
    a3 = h * (start_slope + end_slope) - 2.0 * rise;
  }
  [[nodiscard]] double value(double x) const noexcept { return u0 + x * (a1 + x * (a2 + x * a3)); }
  [[nodiscard]] double derivative_in_x(double x) const noexcept { return a1 + x * (2.0 * a2 + 3.0 * x * a3); }
};

// du/ds at a node: the exact 1/|x'(u)|, limited to 3× the interval's secant slope (Fritsch–Carlson:
// with both end slopes in [0, 3·secant] the Hermite piece is monotone). A zero speed gives the limit.
double limited_slope(double speed, double secant_slope) noexcept {
  if (!(secant_slope > 0.0) || !std::isfinite(secant_slope)) return 0.0;
  const double limit = 3.0 * secant_slope;
  if (!(speed > 0.0)) return limit;
  return std::min(1.0 / speed, limit);
}

// Bisection of one segment [a, b] into node intervals. A piece is accepted when (1) Gauss–Legendre
// on it and on its halves agree within its share of the quadrature tolerance and (2) the Hermite
// inverse built on its ends predicts the midpoint's u to within the inverse tolerance (in s).
class AdaptiveSegmentMeasurer {
 public:
  static constexpr std::size_t max_pieces_per_segment = std::size_t{1} << 16;

  AdaptiveSegmentMeasurer(const std::function<glm::dvec3(double)>& derivative, int max_depth,
                          ArcLengthTable::SegmentNodes& out)
      : derivative_(derivative), max_depth_(max_depth), out_(out) {}

  // coarse: the segment's length by one Gauss–Legendre rule (a first estimate).
  // quadrature_tolerance: allowed error of the segment's length (shared out by width);
  // inverse_tolerance: allowed error in s of u(s) anywhere in the segment.
  void measure(double a, double b, double coarse, double quadrature_tolerance, double inverse_tolerance) {
    const double speed_a = speed(a);
    const double speed_b = speed(b);
    // A zero-length segment gets zero tolerances, which it meets exactly (all estimates are 0).
    quadrature_tolerance_ = quadrature_tolerance;
    inverse_tolerance_ = inverse_tolerance;
    width_ = b - a;
    out_.length.push_back(0.0);
    out_.parameter.push_back(a);
    piece(a, b, coarse, speed_a, speed_b, 0);
  }

  // One Gauss–Legendre rule over [a, b], counted.
  double length(double a, double b) {
    return integrate_gauss_legendre<5>([this](double u) { return speed(u); }, a, b);
  }

 private:
  double speed(double u) {
    ++out_.evaluations;
    return glm::length(derivative_(u));
  }
  void piece(double a, double b, double coarse, double speed_a, double speed_b, int depth) {
    const double middle = 0.5 * (a + b);
    const double left = length(a, middle);
    const double right = length(middle, b);
    const double speed_middle = speed(middle);
    const double fine = left + right;

    const double quadrature_error = std::abs(fine - coarse);
    double inverse_error = 0.0;
    double start_slope = 0.0, end_slope = 0.0;
    if (fine > 0.0) {
      const double secant = (b - a) / fine;
      start_slope = limited_slope(speed_a, secant);
      end_slope = limited_slope(speed_b, secant);
      const HermiteInterval inverse(a, b, fine, start_slope, end_slope);
      // The error in s is about |Δu|·speed; the mean speed guards against a zero speed at the middle.
      const double speed_scale = std::max(speed_middle, fine / (b - a));
      const double x = left / fine;  // the middle's normalised distance
      // Even part of the error: the value at the middle. Odd part (zero at the middle, largest
      // near x = 0.2 and 0.8, ~x²(1−x)²(x−½)): seen in the slope there, and its peak is about
      // a quarter of the slope mismatch per unit x. Slopes limited as at nodes, so a cusp at
      // the middle does not force endless splitting.
      const double value_error = std::abs(inverse.value(x) - middle);
      const double exact_slope = limited_slope(speed_middle, secant) * fine;  // du per unit x
      const double slope_error = 0.25 * std::abs(inverse.derivative_in_x(x) - exact_slope);
      inverse_error = std::max(value_error, slope_error) * speed_scale;
    }
    const bool accurate =
        quadrature_error <= quadrature_tolerance_ * (b - a) / width_ && inverse_error <= inverse_tolerance_;
    // Work is bounded: a segment whose pieces never meet the tolerances (rounding at huge
    // coordinates, say) stops splitting at max_pieces instead of running to 2^max_depth.
    const bool can_split =
        depth < max_depth_ && middle > a && middle < b && out_.length.size() < max_pieces_per_segment;
    if ((accurate && depth >= 1) || !can_split) {
      out_.length.push_back(out_.length.back() + fine);
      out_.parameter.push_back(b);
      out_.start_slope.push_back(start_slope);
      out_.end_slope.push_back(end_slope);
      return;
    }
    piece(a, middle, left, speed_a, speed_middle, depth + 1);
    piece(middle, b, right, speed_middle, speed_b, depth + 1);
  }

  const std::function<glm::dvec3(double)>& derivative_;
  int max_depth_;
  ArcLengthTable::SegmentNodes& out_;
  double quadrature_tolerance_ = 0.0;
  double inverse_tolerance_ = 0.0;
  double width_ = 1.0;
};

ArcLengthTable::SegmentNodes measure_by_chords(const std::function<glm::dvec3(double)>& position, double a, double b,
                                               int chords) {
  ArcLengthTable::SegmentNodes out;
  out.length.reserve(static_cast<std::size_t>(chords) + 1);
  out.parameter.reserve(static_cast<std::size_t>(chords) + 1);
  glm::dvec3 previous = position(a);
  out.length.push_back(0.0);
  out.parameter.push_back(a);
  for (int i = 1; i <= chords; ++i) {
    const double u = i == chords ? b : a + (b - a) * static_cast<double>(i) / chords;
    const glm::dvec3 point = position(u);
    out.length.push_back(out.length.back() + glm::length(point - previous));
    out.parameter.push_back(u);
    previous = point;
  }
  out.evaluations = static_cast<std::size_t>(chords) + 1;
  // Catmull-Rom slopes need neighbours across segments: ArcLengthTable assigns them after splicing.
  out.start_slope.assign(static_cast<std::size_t>(chords), 0.0);
  out.end_slope.assign(static_cast<std::size_t>(chords), 0.0);
  return out;
}

}  // namespace

ArcLengthMethod arc_length_method_from_name(std::string_view name) {
  if (name == "chords") return ArcLengthMethod::chords;
  if (name == "adaptive") return ArcLengthMethod::adaptive;
  throw std::invalid_argument("unknown arc-length method \"" + std::string(name) +
                              "\" (expected \"chords\" or \"adaptive\")");
}

std::string_view arc_length_method_name(ArcLengthMethod method) noexcept {
  return method == ArcLengthMethod::chords ? "chords" : "adaptive";
}

void ArcLengthOptions::validate() const {
  if (method != ArcLengthMethod::chords && method != ArcLengthMethod::adaptive)
    throw std::invalid_argument("ArcLengthOptions: unknown method");
  if (chords_per_segment < 1)
    throw std::invalid_argument("ArcLengthOptions: chords_per_segment must be >= 1, got " +
                                std::to_string(chords_per_segment));
  if (!(relative_tolerance > 0.0) || !std::isfinite(relative_tolerance))
    throw std::invalid_argument("ArcLengthOptions: relative_tolerance must be finite and > 0");
  if (!(inverse_relative_tolerance > 0.0) || !std::isfinite(inverse_relative_tolerance))
    throw std::invalid_argument("ArcLengthOptions: inverse_relative_tolerance must be finite and > 0");
  if (max_subdivision_depth < 1 || max_subdivision_depth > 60)
    throw std::invalid_argument("ArcLengthOptions: max_subdivision_depth must be in [1, 60], got " +
                                std::to_string(max_subdivision_depth));
}

ArcLengthTable::ArcLengthTable(const MeasuredCurve& curve, std::vector<double> segment_boundaries,
                               ArcLengthOptions options)
    : options_(options) {
  options_.validate();
  check_curve(curve);
  if (segment_boundaries.size() < 2)
    throw std::invalid_argument("ArcLengthTable: need at least 2 segment boundaries, got " +
                                std::to_string(segment_boundaries.size()));
  for (std::size_t i = 0; i < segment_boundaries.size(); ++i) {
    if (!std::isfinite(segment_boundaries[i]))
      throw std::invalid_argument("ArcLengthTable: segment boundary " + std::to_string(i) + " is not finite");
    if (i > 0 && !(segment_boundaries[i] > segment_boundaries[i - 1]))
      throw std::invalid_argument("ArcLengthTable: segment boundary " + std::to_string(i) + " does not increase");
  }
  const std::size_t segments = segment_boundaries.size() - 1;
  segment_boundary_ = std::move(segment_boundaries);
  segment_length_.assign(segments, 0.0);
  // Start as if every segment had no intervals, then splice all of them in.
  segment_first_node_.assign(segments + 1, 0);
  nodes_ = {Node{0.0, segment_boundary_.front(), 0.0, 0.0}};

  std::vector<SegmentNodes> pieces = measure_segments(curve, 0, segments - 1);
  splice(0, segments - 1, pieces);
}

void ArcLengthTable::remeasure(const MeasuredCurve& curve, std::size_t first_segment, std::size_t last_segment) {
  check_curve(curve);
  if (first_segment > last_segment || last_segment >= segment_count())
    throw std::invalid_argument("ArcLengthTable::remeasure: segment range [" + std::to_string(first_segment) + ", " +
                                std::to_string(last_segment) + "] is not within the " +
                                std::to_string(segment_count()) + " segments");
  std::vector<SegmentNodes> pieces = measure_segments(curve, first_segment, last_segment);
  splice(first_segment, last_segment, pieces);
}

void ArcLengthTable::check_curve(const MeasuredCurve& curve) const {
  if (options_.method == ArcLengthMethod::chords && !curve.position)
    throw std::invalid_argument("ArcLengthTable: the chords method needs the curve's position function");
  if (options_.method == ArcLengthMethod::adaptive && !curve.derivative)
    throw std::invalid_argument("ArcLengthTable: the adaptive method needs the curve's derivative function");
}

std::vector<ArcLengthTable::SegmentNodes> ArcLengthTable::measure_segments(const MeasuredCurve& curve,
                                                                           std::size_t first_segment,
                                                                           std::size_t last_segment) const {
  std::vector<SegmentNodes> pieces(last_segment - first_segment + 1);
  if (options_.method == ArcLengthMethod::chords) {
    for (std::size_t i = first_segment; i <= last_segment; ++i)
      pieces[i - first_segment] = measure_by_chords(curve.position, segment_boundary_[i], segment_boundary_[i + 1],
                                                    options_.chords_per_segment);
    return pieces;
  }
  // Pass 1: a first length per segment, for the tolerances. The inverse tolerance is relative to
  // the whole path (its error is a maximum, not a sum), estimated from the segments kept plus these.
  std::vector<double> coarse(pieces.size());
  double path_length_estimate = length();
  for (std::size_t i = first_segment; i <= last_segment; ++i) {
    AdaptiveSegmentMeasurer measurer(curve.derivative, options_.max_subdivision_depth, pieces[i - first_segment]);
    coarse[i - first_segment] = measurer.length(segment_boundary_[i], segment_boundary_[i + 1]);
    path_length_estimate += coarse[i - first_segment] - segment_length_[i];
  }
  const double inverse_tolerance = options_.inverse_relative_tolerance * std::max(path_length_estimate, 0.0);
  // Pass 2: bisection to the tolerances. The quadrature tolerance is each segment's share, so the
  // path length's error stays within relative_tolerance of the path length.
  for (std::size_t i = first_segment; i <= last_segment; ++i) {
    AdaptiveSegmentMeasurer measurer(curve.derivative, options_.max_subdivision_depth, pieces[i - first_segment]);
    const double segment_coarse = coarse[i - first_segment];
    measurer.measure(segment_boundary_[i], segment_boundary_[i + 1], segment_coarse,
                     options_.relative_tolerance * segment_coarse, inverse_tolerance);
  }
  return pieces;
}

void ArcLengthTable::splice(std::size_t first_segment, std::size_t last_segment, std::vector<SegmentNodes>& pieces) {
  const std::size_t kept_prefix = segment_first_node_[first_segment];    // nodes [0, kept_prefix] stay
  const std::size_t old_suffix = segment_first_node_[last_segment + 1];  // nodes after this shift in s

  std::size_t new_intervals = 0;
  for (const SegmentNodes& piece : pieces) new_intervals += piece.length.size() - 1;
  const std::size_t old_intervals = nodes_.size() - 1;
  std::vector<Node> nodes;
  nodes.reserve(kept_prefix + new_intervals + (old_intervals - old_suffix) + 1);  // exact: table_bytes() is true
  nodes.assign(nodes_.begin(), nodes_.begin() + static_cast<std::ptrdiff_t>(kept_prefix) + 1);

  std::vector<std::size_t> first_nodes = segment_first_node_;
  for (std::size_t i = first_segment; i <= last_segment; ++i) {
    const SegmentNodes& piece = pieces[i - first_segment];
    curve_evaluations_ += piece.evaluations;
    first_nodes[i] = nodes.size() - 1;
    const double segment_start = nodes.back().length;
    for (std::size_t k = 1; k < piece.length.size(); ++k) {
      // The interval ending here starts at the previous node: its slopes go there.
      nodes.back().start_slope = piece.start_slope[k - 1];
      nodes.back().end_slope = piece.end_slope[k - 1];
      nodes.push_back({segment_start + piece.length[k], piece.parameter[k], 0.0, 0.0});
    }
    // The segment's end node is its exact boundary, whatever rounding the bisection did.
    nodes.back().parameter = segment_boundary_[i + 1];
    segment_length_[i] = piece.length.back();
  }
  const std::size_t new_suffix = nodes.size() - 1;
  const double shift = nodes.back().length - nodes_[old_suffix].length;
  // The kept node at the junction carries the slopes of the old interval that starts there.
  nodes.back().start_slope = nodes_[old_suffix].start_slope;
  nodes.back().end_slope = nodes_[old_suffix].end_slope;
  for (std::size_t k = old_suffix + 1; k < nodes_.size(); ++k) {
    Node node = nodes_[k];
    node.length += shift;
    nodes.push_back(node);
  }
  for (std::size_t i = last_segment + 1; i < first_nodes.size(); ++i)
    first_nodes[i] = first_nodes[i] - old_suffix + new_suffix;

  nodes_ = std::move(nodes);
  segment_first_node_ = std::move(first_nodes);
  if (options_.method == ArcLengthMethod::chords) assign_chord_slopes();
  build_length_index();
}

void ArcLengthTable::build_length_index() {
  const std::size_t intervals = nodes_.size() - 1;
  if (intervals > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("ArcLengthTable: more than 2^32 node intervals");
  const double total = nodes_.back().length;
  if (intervals == 0 || !(total > 0.0)) {
    bucket_first_interval_.clear();
    buckets_per_length_ = 0.0;
    return;
  }
  const std::size_t buckets = intervals;  // about one node per bucket on average
  buckets_per_length_ = static_cast<double>(buckets) / total;
  bucket_first_interval_.assign(buckets + 1, 0);
  std::size_t k = 0;
  for (std::size_t j = 0; j <= buckets; ++j) {
    const double s = static_cast<double>(j) / buckets_per_length_;
    while (k + 1 < intervals && nodes_[k + 1].length <= s) ++k;
    bucket_first_interval_[j] = static_cast<std::uint32_t>(k);
  }
}

// The interval k with s_k <= s < s_{k+1}, for 0 < s < length(): zero-length intervals are skipped.
std::size_t ArcLengthTable::interval_at_length(double s) const noexcept {
  const std::size_t buckets = bucket_first_interval_.size() - 1;
  const auto j = std::min(static_cast<std::size_t>(s * buckets_per_length_), buckets - 1);
  std::size_t k = bucket_first_interval_[j];
  const std::size_t last = bucket_first_interval_[j + 1];
  // Rounding of s·B may land one bucket late: step back if the bucket starts after s.
  while (k > 0 && nodes_[k].length > s) --k;
  if (last - k > 8) {
    const auto after = std::upper_bound(nodes_.begin() + static_cast<std::ptrdiff_t>(k) + 1,
                                        nodes_.begin() + static_cast<std::ptrdiff_t>(last) + 1, s,
                                        [](double value, const Node& node) { return value < node.length; });
    return static_cast<std::size_t>(after - nodes_.begin()) - 1;
  }
  while (k < last && nodes_[k + 1].length <= s) ++k;
  return k;
}

// Catmull-Rom with the s_i as knots: the slope at a node is the secant over its two neighbours
// (one-sided at the ends); a zero span (repeated points) gives slope 0.
void ArcLengthTable::assign_chord_slopes() noexcept {
  const std::size_t last = nodes_.size() - 1;
  auto node_slope = [&](std::size_t j) {
    const std::size_t before = j > 0 ? j - 1 : j;
    const std::size_t after = j < last ? j + 1 : j;
    const double span = nodes_[after].length - nodes_[before].length;
    return span > 0.0 ? (nodes_[after].parameter - nodes_[before].parameter) / span : 0.0;
  };
  double slope_here = node_slope(0);
  for (std::size_t k = 0; k < last; ++k) {
    const double slope_next = node_slope(k + 1);
    nodes_[k].start_slope = slope_here;
    nodes_[k].end_slope = slope_next;
    slope_here = slope_next;
  }
}

double ArcLengthTable::parameter_at_length(double s) const noexcept {
  if (!(s > 0.0)) return nodes_.front().parameter;
  if (s >= nodes_.back().length) return nodes_.back().parameter;
  const std::size_t k = interval_at_length(s);  // s_k <= s < s_{k+1}, so h > 0 below
  const Node& start = nodes_[k];
  const Node& end = nodes_[k + 1];
  const double h = end.length - start.length;
  const HermiteInterval inverse(start.parameter, end.parameter, h, start.start_slope, start.end_slope);
  return std::clamp(inverse.value((s - start.length) / h), start.parameter, end.parameter);
}

double ArcLengthTable::parameter_slope_at_length(double s, Side side) const noexcept {
  const double length = nodes_.back().length;
  const bool left = side == Side::left;
  if (std::isnan(s) || s < 0.0 || (s == 0.0 && left) || s > length || (s == length && !left) || !(length > 0.0))
    return 0.0;
  std::size_t k = s >= length ? nodes_.size() - 1 : interval_at_length(s);  // s_k <= s < s_{k+1}
  double x = 0.0;
  if (left && s == nodes_[k].length) {
    // The left limit belongs to the last interval ending at s that has a length (a held segment
    // makes zero-length intervals, where u jumps).
    while (k > 0 && !(nodes_[k - 1].length < s)) --k;
    if (k == 0) return 0.0;
    --k;
    x = 1.0;
  }
  const Node& start = nodes_[k];
  const Node& end = nodes_[k + 1];
  const double h = end.length - start.length;
  if (!(h > 0.0)) return 0.0;
  if (x == 0.0) x = (s - start.length) / h;
  const HermiteInterval inverse(start.parameter, end.parameter, h, start.start_slope, start.end_slope);
  return inverse.derivative_in_x(x) / h;
}

double ArcLengthTable::length_at_parameter(double u) const noexcept {
  if (!(u > nodes_.front().parameter)) return 0.0;
  if (u >= nodes_.back().parameter) return nodes_.back().length;
  const auto after = std::upper_bound(nodes_.begin(), nodes_.end(), u,
                                      [](double value, const Node& node) { return value < node.parameter; });
  const auto k = static_cast<std::size_t>(after - nodes_.begin()) - 1;
  const Node& start = nodes_[k];
  const Node& end = nodes_[k + 1];
  const double s0 = start.length;
  const double h = end.length - s0;
  if (!(h > 0.0)) return s0;
  const double u0 = start.parameter;
  const double u1 = end.parameter;
  const HermiteInterval inverse(u0, u1, h, start.start_slope, start.end_slope);
  // Solve inverse(x) = u for x in [0, 1]: Newton, kept inside a bisection bracket.
  double low = 0.0, high = 1.0;
  double x = std::clamp((u - u0) / (u1 - u0), 0.0, 1.0);
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double residual = inverse.value(x) - u;
    if (residual == 0.0) break;
    if (residual < 0.0)
      low = x;
    else
      high = x;
    if (high - low <= 4.0 * std::numeric_limits<double>::epsilon()) break;
    const double slope = inverse.derivative_in_x(x);
    double next_x = slope > 0.0 ? x - residual / slope : 0.5 * (low + high);
    if (!(next_x > low && next_x < high)) next_x = 0.5 * (low + high);
    if (std::abs(next_x - x) <= 1e-16) {
      x = next_x;
      break;
    }
    x = next_x;
  }
  return s0 + x * h;
}

double ArcLengthTable::segment_length(std::size_t segment) const noexcept {
  return segment < segment_length_.size() ? segment_length_[segment] : 0.0;
}

double ArcLengthTable::length_at_segment_start(std::size_t segment) const noexcept {
  if (segment >= segment_length_.size()) return length();
  return nodes_[segment_first_node_[segment]].length;
}

std::size_t ArcLengthTable::table_bytes() const noexcept {
  return sizeof(double) * (segment_boundary_.capacity() + segment_length_.capacity()) +
         sizeof(Node) * nodes_.capacity() + sizeof(std::size_t) * segment_first_node_.capacity() +
         sizeof(std::uint32_t) * bucket_first_interval_.capacity();
}

double ArcLengthTable::bytes_per_segment() const noexcept {
  return segment_count() == 0 ? 0.0 : static_cast<double>(table_bytes()) / static_cast<double>(segment_count());
}

}  // namespace pace::anim
