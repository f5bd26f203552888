#pragma once
// Arc length s(u) of a piecewise parametric curve and its inverse u(s), as a table of nodes
// (s_i, u_i) with cubic Hermite interpolation of u between them. Works on any curve given as
// position / derivative functions plus its segment boundaries; path_arc_length.h binds it to Path.
//
// Two methods, chosen per path (the scene file names them "chords" / "adaptive"):
//  - chords: the textbook method. Each segment is cut into equal-u chords whose lengths are summed;
//    u(s) is a Catmull-Rom curve with the s_i as knots and the u_i as values. Chords undershoot the
//    true length, and the inverse may wiggle slightly (it is clamped to each node interval).
//  - adaptive (default): segment lengths by adaptive Gauss–Legendre quadrature, nodes placed where
//    the Hermite inverse needs them, slopes du/ds = 1/|x'(u)| at the nodes limited to 3× the secant
//    slope (Fritsch–Carlson), so u(s) is monotone and a zero speed (cusp, held segment) is harmless.
//
// Units: u is the curve parameter, s is distance in scene units along the curve from u_begin.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "pace/anim/side.h"

namespace pace::anim {

enum class ArcLengthMethod { chords, adaptive };

// "chords" / "adaptive"; anything else throws std::invalid_argument naming the text.
ArcLengthMethod arc_length_method_from_name(std::string_view name);
std::string_view arc_length_method_name(ArcLengthMethod method) noexcept;

struct ArcLengthOptions {
  ArcLengthMethod method = ArcLengthMethod::adaptive;
  int chords_per_segment = 50;  // chords method: equal-u chords per segment, >= 1
  // adaptive: error of each segment's length, as a fraction of it (so the path length is within
  // this fraction too), by Gauss–Legendre quadrature.
  double relative_tolerance = 1e-9;
  // adaptive: error in s of u(s), i.e. |s(u(s)) − s|, as a fraction of the path length; decides
  // where table nodes go (the Hermite inverse error shrinks as the 4th power of the spacing).
  // Checked by an estimate at each interval's middle: measured errors stay within ~1.3x of it.
  double inverse_relative_tolerance = 1e-9;
  int max_subdivision_depth = 40;  // adaptive: bisection levels per segment, caps work at cusps;
                                   // work is also capped at 65,536 node intervals per segment
  // One Newton step on the curve itself after each table lookup (6 more derivative evaluations);
  // the table cannot do it alone, so PositionMotion applies it (see polish_parameter).
  bool newton_polish = false;

  // Throws std::invalid_argument naming the bad field.
  void validate() const;
};

// The curve to measure, used only during construction / remeasure (never stored).
struct MeasuredCurve {
  std::function<glm::dvec3(double)> position;    // x(u); needed by the chords method
  std::function<glm::dvec3(double)> derivative;  // dx/du; needed by the adaptive method
};

class ArcLengthTable {
 public:
  // An empty table: no segments, length 0, u(s) = 0.
  ArcLengthTable() = default;

  // segment_boundaries: u_0 < u_1 < ... < u_n for n >= 1 segments (strictly increasing, finite;
  // otherwise std::invalid_argument naming the index). Throws if options are invalid or the
  // function the method needs is missing.
  ArcLengthTable(const MeasuredCurve& curve, std::vector<double> segment_boundaries, ArcLengthOptions options = {});

  // Re-measures segments first..last (inclusive) of a curve whose shape changed only there;
  // the other segments' nodes are kept (shifted in s). Throws std::invalid_argument on a bad range.
  void remeasure(const MeasuredCurve& curve, std::size_t first_segment, std::size_t last_segment);

  // u(s): s clamped to [0, length()]. Never NaN (a NaN s gives u_begin).
  [[nodiscard]] double parameter_at_length(double s) const noexcept;
  // du/ds of the table's u(s) at s: the exact derivative of the function parameter_at_length()
  // evaluates (for the adaptive method, 1/|x'(u)| at the nodes, limited where the speed is near 0),
  // with the one-sided limit from `side` at a node; 0 where u(s) is clamped (outside [0, length]).
  [[nodiscard]] double parameter_slope_at_length(double s, Side side) const noexcept;
  // s(u): u clamped to [u_begin, u_end]; the inverse of the table's u(s).
  [[nodiscard]] double length_at_parameter(double u) const noexcept;

  [[nodiscard]] double length() const noexcept { return nodes_.back().length; }
  [[nodiscard]] std::size_t segment_count() const noexcept { return segment_length_.size(); }
  [[nodiscard]] double segment_length(std::size_t segment) const noexcept;
  // Distance from u_begin to the start of segment.
  [[nodiscard]] double length_at_segment_start(std::size_t segment) const noexcept;
  [[nodiscard]] double u_begin() const noexcept { return nodes_.front().parameter; }
  [[nodiscard]] double u_end() const noexcept { return nodes_.back().parameter; }
  [[nodiscard]] const ArcLengthOptions& options() const noexcept { return options_; }

  [[nodiscard]] std::size_t node_count() const noexcept { return nodes_.size(); }
  // Heap bytes held by the node and segment arrays.
  [[nodiscard]] std::size_t table_bytes() const noexcept;
  [[nodiscard]] double bytes_per_segment() const noexcept;

  // Instrumented counter: calls of position() or derivative() made measuring, since construction
  // (a remeasure adds only what it re-measured).
  [[nodiscard]] std::size_t curve_evaluations() const noexcept { return curve_evaluations_; }

  // A table node: distance s_i and parameter u_i, and the Hermite slopes du/ds of the interval
  // from this node to the next at its start and its end (0 on the last node). Interleaved so
  // that a lookup touches one or two cache lines.
  struct Node {
    double length = 0.0;     // s_i, non-decreasing
    double parameter = 0.0;  // u_i, increasing
    double start_slope = 0.0;
    double end_slope = 0.0;
  };
  [[nodiscard]] std::span<const Node> nodes() const noexcept { return nodes_; }

  // The measured pieces of one segment, in segment-local s (0 at the segment start): the
  // measuring pass's output before it is spliced into the table (public for its helpers).
  struct SegmentNodes {
    std::vector<double> length;                  // node s, first is 0
    std::vector<double> parameter;               // node u, first is the segment start, last its end
    std::vector<double> start_slope, end_slope;  // per interval, du/ds
    std::size_t evaluations = 0;
  };

 private:
  void check_curve(const MeasuredCurve& curve) const;
  [[nodiscard]] std::vector<SegmentNodes> measure_segments(const MeasuredCurve& curve, std::size_t first_segment,
                                                           std::size_t last_segment) const;
  void splice(std::size_t first_segment, std::size_t last_segment, std::vector<SegmentNodes>& pieces);
  void assign_chord_slopes() noexcept;
  void build_length_index();
  [[nodiscard]] std::size_t interval_at_length(double s) const noexcept;

  ArcLengthOptions options_{};
  std::vector<double> segment_boundary_{0.0};
  std::vector<double> segment_length_;
  std::vector<std::size_t> segment_first_node_{0};  // segment i owns nodes [first_i, first_{i+1}]
  std::vector<Node> nodes_{Node{}};
  // Uniform buckets over [0, length]: bucket j holds the interval containing s = j·length/B, so a
  // lookup starts next to its interval instead of binary-searching the whole table.
  std::vector<std::uint32_t> bucket_first_interval_;
  double buckets_per_length_ = 0.0;
  std::size_t curve_evaluations_ = 0;
};

}  // namespace pace::anim
