// libFuzzer target: the anim constructors, editors and evaluators on hostile numbers.
// Bytes decode into knots / points / options; constructing may throw std::invalid_argument (that is
// the validation working), anything else escaping is a bug, and so is a NaN out of an evaluator, a
// result outside its documented range, or a cursor that changes an answer.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include <glm/vec3.hpp>

#include "fuzz_input.h"
#include "pace/anim/arc_length.h"
#include "pace/anim/curve.h"
#include "pace/anim/distance_timing.h"
#include "pace/anim/path.h"
#include "pace/anim/position_motion.h"

namespace {

using pace::fuzz::fail;
using pace::fuzz::FuzzInput;
using pace::fuzz::require_not_nan;
namespace anim = pace::anim;

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Strictly increasing when `sorted` (most of the time), otherwise whatever the bytes say.
std::vector<double> increasing_numbers(FuzzInput& in, std::size_t count, bool sorted) {
  std::vector<double> out;
  double next = in.ordinary();
  for (std::size_t i = 0; i < count; ++i) {
    out.push_back(sorted ? next : in.number());
    next += in.step();
  }
  return out;
}

// Times worth evaluating at: the given interior points, their midpoints, just outside, the specials.
std::vector<double> probe_times(FuzzInput& in, const std::vector<double>& interior) {
  std::vector<double> t = interior;
  for (std::size_t i = 0; i + 1 < interior.size(); ++i) t.push_back(0.5 * (interior[i] + interior[i + 1]));
  if (!interior.empty()) {
    t.push_back(interior.front() - 1.0);
    t.push_back(interior.back() + 1.0);
    t.push_back(std::nextafter(interior.back(), -infinity));
  }
  for (double special :
       {nan, infinity, -infinity, std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(), 0.0, -0.0})
    t.push_back(special);
  for (int i = in.integer(0, 4); i > 0; --i) t.push_back(in.number());
  return t;
}

// PACE_FUZZ_DUMP=1 prints what the bytes decoded into, to turn a crash file into a unit test.
const bool dump = std::getenv("PACE_FUZZ_DUMP") != nullptr;

void dump_curve(const anim::Curve& curve) {
  if (!dump) return;
  std::fprintf(stderr, "curve before=%d after=%d\n", static_cast<int>(curve.before()), static_cast<int>(curve.after()));
  for (const anim::Knot& k : curve.knots())
    std::fprintf(stderr, "  knot t=%.17g v=%.17g in=%.17g out=%.17g rule=%d broken=%d interp=%d\n", k.time, k.value,
                 k.in_slope, k.out_slope, static_cast<int>(k.rule), k.broken, static_cast<int>(k.interpolation));
}

void check_curve_invariants(const anim::Curve& curve) {
  dump_curve(curve);
  const auto knots = curve.knots();
  if (knots.empty()) fail("a curve without knots");
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const anim::Knot& k = knots[i];
    if (!std::isfinite(k.time) || !std::isfinite(k.value)) fail("non-finite knot kept", static_cast<double>(i));
    if (i > 0 && !(knots[i - 1].time < k.time)) fail("knot times not strictly increasing", static_cast<double>(i));
  }
}

std::vector<double> knot_times(const anim::Curve& curve) {
  std::vector<double> times;
  for (const anim::Knot& k : curve.knots()) times.push_back(k.time);
  return times;
}

void check_curve_evaluation(FuzzInput& in, const anim::Curve& curve) {
  std::vector<double> times = probe_times(in, knot_times(curve));
  for (double t : times) {
    if (dump) std::fprintf(stderr, "  evaluate at t=%.17g\n", t);
    const anim::CurveSample sample = curve.evaluate(t);
    require_not_nan(sample.value, "Curve::evaluate value is NaN");
    require_not_nan(sample.slope, "Curve::evaluate slope is NaN");
    require_not_nan(curve.value(t), "Curve::value is NaN");
    require_not_nan(curve.second_derivative(t), "Curve::second_derivative is NaN");
    const std::size_t segment = curve.segment_at(t);
    if (segment >= std::max<std::size_t>(curve.segment_count(), 1)) fail("segment_at out of range", t);
  }
  // A cursor only speeds up the lookup: with increasing or arbitrary times, the answers stay the same.
  anim::CurveCursor cursor;
  std::sort(times.begin(), times.end(), [](double a, double b) { return std::isnan(b) ? !std::isnan(a) : a < b; });
  if (in.flag()) std::reverse(times.begin(), times.end());
  for (double t : times) {
    const anim::CurveSample with_cursor = curve.evaluate(t, cursor);
    const anim::CurveSample without = curve.evaluate(t);
    if (std::isnan(with_cursor.value) || with_cursor.value != without.value || std::isnan(with_cursor.slope) ||
        with_cursor.slope != without.slope)
      fail("Curve::evaluate with a cursor differs from without", t);
  }
}

anim::Curve make_knot_curve(FuzzInput& in) {
  const std::size_t count = in.integer<std::size_t>(0, 10);
  const bool sorted = in.integer(0, 7) != 0;
  const std::vector<double> times = increasing_numbers(in, count, sorted);
  std::vector<anim::Knot> knots;
  for (double t : times) {
    anim::Knot k;
    k.time = t;
    k.value = in.flag() ? in.ordinary() : in.number();
    k.in_slope = in.flag() ? in.ordinary() : in.number();
    k.out_slope = in.flag() ? k.in_slope : in.number();
    k.rule = in.choice<anim::SlopeRule>(5);
    k.broken = in.flag();
    k.interpolation = in.choice<anim::Interpolation>(3);
    knots.push_back(k);
  }
  const auto before = in.choice<anim::Extrapolation>(2);
  const auto after = in.choice<anim::Extrapolation>(2);
  return anim::Curve(std::move(knots), before, after);
}

// One edit of the many Curve offers; std::invalid_argument from a bad argument is fine.
void edit_curve(FuzzInput& in, anim::Curve& curve) {
  const std::size_t knot = in.integer<std::size_t>(0, curve.size());  // one past the end, now and then
  const std::size_t segments_before = curve.segment_count();
  std::optional<anim::SegmentRange> changed;
  switch (in.integer(0, 11)) {
    case 0: changed = curve.set_value(knot, in.number()); break;
    case 1: changed = curve.set_in_slope(knot, in.number()); break;
    case 2: changed = curve.set_out_slope(knot, in.number()); break;
    case 3: changed = curve.set_slopes(knot, in.number(), in.number()); break;
    case 4: changed = curve.set_slope(knot, in.number()); break;
    case 5: changed = curve.set_rule(knot, in.choice<anim::SlopeRule>(5)); break;
    case 6: changed = curve.set_interpolation(knot, in.choice<anim::Interpolation>(3)); break;
    case 7: changed = curve.break_slopes(knot); break;
    case 8: changed = curve.unify_slopes(knot); break;
    case 9: {
      // Splitting a segment must not change the curve's shape.
      const double t =
          in.flag() ? in.number() : std::lerp(curve.start_time(), curve.end_time(), in.integer(1, 15) / 16.0);
      const double before = curve.value(t);
      const std::size_t index = curve.insert_knot(t);
      if (index >= curve.size() || curve.knots()[index].time != t) fail("insert_knot index wrong", t);
      const double after = curve.value(t);
      if (std::abs(before) < 1e6 && !(std::abs(after - before) <= 1e-6 * (1.0 + std::abs(before))))
        fail("insert_knot changed the value at the new knot", after - before);
      break;
    }
    case 10: changed = curve.remove_knot(knot); break;
    case 11: {
      const double t = in.flag() ? in.number() : in.ordinary();
      if (curve.move_knot(knot, t) != knot) fail("move_knot changed the knot's index", t);
      break;
    }
  }
  if (changed && !changed->empty() && changed->last >= std::max(curve.segment_count(), segments_before))
    fail("edit returned a segment range past the last segment", static_cast<double>(changed->last));
}

void fuzz_curve(FuzzInput& in) {
  std::optional<anim::Curve> curve;
  try {
    curve.emplace(make_knot_curve(in));
  } catch (const std::invalid_argument&) {
    return;
  }
  check_curve_invariants(*curve);
  check_curve_evaluation(in, *curve);
  for (int edits = in.integer(0, 12); edits > 0 && !in.empty(); --edits) {
    try {
      edit_curve(in, *curve);
    } catch (const std::invalid_argument&) {}
    check_curve_invariants(*curve);
  }
  check_curve_evaluation(in, *curve);
}

void fuzz_curve_from_values(FuzzInput& in) {
  const std::size_t count = in.integer<std::size_t>(0, 10);
  const std::vector<double> times = increasing_numbers(in, count, in.integer(0, 7) != 0);
  std::vector<double> values;
  for (std::size_t i = 0, n = in.flag() ? count : in.integer<std::size_t>(0, 10); i < n; ++i)
    values.push_back(in.flag() ? in.ordinary() : in.number());
  try {
    const anim::Curve curve =
        anim::Curve::from_values(times, values, in.choice<anim::SlopeRule>(5), in.choice<anim::Interpolation>(3));
    check_curve_invariants(curve);
    check_curve_evaluation(in, curve);
  } catch (const std::invalid_argument&) {}
}

glm::dvec3 point(FuzzInput& in) {
  if (in.integer(0, 7) == 0) return {in.number(), in.number(), in.number()};
  return {in.ordinary(), in.ordinary(), in.ordinary()};
}

anim::Path make_path(FuzzInput& in) {
  const int kind = in.integer(0, 2);
  const std::size_t count = in.integer<std::size_t>(0, 9);
  std::vector<glm::dvec3> points;
  for (std::size_t i = 0; i < count; ++i) points.push_back(point(in));
  if (dump) {
    std::fprintf(stderr, "path kind=%d (0 catmull-rom, 1 hermite, 2 bspline)\n", kind);
    for (const glm::dvec3& p : points) std::fprintf(stderr, "  point %.17g %.17g %.17g\n", p.x, p.y, p.z);
  }
  if (kind == 2) return anim::Path::bspline(std::move(points));
  std::vector<double> params;
  if (in.flag()) {
    const std::size_t param_count = in.integer(0, 7) == 0 ? in.integer<std::size_t>(0, 10) : count;
    params = increasing_numbers(in, param_count, in.integer(0, 7) != 0);
  }
  if (dump)
    for (double u : params) std::fprintf(stderr, "  param %.17g\n", u);
  if (kind == 0) return anim::Path::catmull_rom(std::move(points), std::move(params));
  std::vector<glm::dvec3> tangents;
  const std::size_t tangent_count = in.integer(0, 7) == 0 ? in.integer<std::size_t>(0, 10) : count;
  for (std::size_t i = 0; i < tangent_count; ++i) tangents.push_back(point(in));
  return anim::Path::hermite(std::move(points), std::move(tangents), std::move(params));
}

std::vector<double> path_probe_parameters(FuzzInput& in, const anim::Path& path) {
  std::vector<double> boundaries;
  for (std::size_t i = 0; i < path.segment_count(); ++i) boundaries.push_back(path.segment_start(i));
  boundaries.push_back(path.u_end());
  return probe_times(in, boundaries);
}

void require_not_nan(const glm::dvec3& v, const char* what) {
  for (int axis = 0; axis < 3; ++axis) require_not_nan(v[axis], what);
}

std::vector<double> boundaries(const anim::Path& path);

void check_path_evaluation(FuzzInput& in, const anim::Path& path) {
  if (path.segment_count() == 0 || !(path.u_begin() < path.u_end())) fail("a path with no parameter range");
  for (double u : path_probe_parameters(in, path)) {
    require_not_nan(path.position(u), "Path::position is NaN");
    require_not_nan(path.derivative(u), "Path::derivative is NaN");
    require_not_nan(path.second_derivative(u), "Path::second_derivative is NaN");
    const anim::PathSample sample = path.evaluate(u);
    require_not_nan(sample.position, "Path::evaluate position is NaN");
    require_not_nan(sample.derivative, "Path::evaluate derivative is NaN");
    if (path.segment_at(u) >= path.segment_count()) fail("Path::segment_at out of range", u);
  }
}

anim::ArcLengthOptions arc_length_options(FuzzInput& in) {
  anim::ArcLengthOptions options;
  options.method = in.choice<anim::ArcLengthMethod>(2);
  const int chords_kind = in.integer(0, 7);
  options.chords_per_segment = chords_kind == 0 ? in.integer(-2, 0) : in.integer(1, chords_kind == 1 ? 2000 : 60);
  // The scene format allows relative tolerances in [1e-14, 0.1] (the inverse one stays at its
  // default). Below ~1e-15 a tolerance cannot be met in double precision and the bisection runs to
  // max_subdivision_depth everywhere: 2^depth work per segment, by design. So unattainable or
  // invalid tolerances only come with a depth of at most 16.
  auto tolerance = [&in](double usual) {
    switch (in.integer(0, 15)) {
      case 0: return in.number();
      case 1: return usual;
      default: return std::pow(10.0, -in.integer(1, 14));
    }
  };
  options.relative_tolerance = tolerance(1e-9);
  options.inverse_relative_tolerance = in.flag() ? 1e-9 : tolerance(1e-9);
  const int depth_kind = in.integer(0, 7);
  options.max_subdivision_depth = depth_kind == 0 ? in.integer(-1, 61) : depth_kind < 4 ? in.integer(1, 24) : 40;
  const bool attainable = options.relative_tolerance >= 1e-14 && options.inverse_relative_tolerance >= 1e-14;
  if (!attainable && options.max_subdivision_depth > 16) options.max_subdivision_depth = 16;
  // Tolerances near 1e-14 on a path with very uneven params (a 1e-6 gap) take ~2M nodes and
  // seconds per path: correct but slow, so kept shallow here (scene files allow ≥ 1e-12 only).
  const double tightest = std::min(options.relative_tolerance, options.inverse_relative_tolerance);
  if (tightest < 1e-11 && options.max_subdivision_depth > 16) options.max_subdivision_depth = 16;
  if (dump)
    std::fprintf(stderr, "arc length method=%d chords=%d tolerance=%g inverse_tolerance=%g depth=%d\n",
                 static_cast<int>(options.method), options.chords_per_segment, options.relative_tolerance,
                 options.inverse_relative_tolerance, options.max_subdivision_depth);
  return options;
}

anim::MeasuredCurve measured(const anim::Path& path) {
  return {[&path](double u) { return path.position(u); }, [&path](double u) { return path.derivative(u); }};
}

std::vector<double> boundaries(const anim::Path& path) {
  std::vector<double> out;
  for (std::size_t i = 0; i < path.segment_count(); ++i) out.push_back(path.segment_start(i));
  out.push_back(path.u_end());
  return out;
}

void check_arc_length_table(FuzzInput& in, const anim::ArcLengthTable& table) {
  const double length = table.length();
  require_not_nan(length, "ArcLengthTable::length is NaN");
  if (length < 0.0) fail("negative arc length", length);
  std::vector<double> lengths = {0.0, length, 0.5 * length, -1.0, length + 1.0, nan, infinity, -infinity};
  for (int i = 0; i < 8; ++i) lengths.push_back(length * in.integer(0, 64) / 64.0);
  std::sort(lengths.begin(), lengths.end(), [](double a, double b) { return std::isnan(b) ? !std::isnan(a) : a < b; });
  double previous_u = -infinity;
  for (double s : lengths) {
    const double u = table.parameter_at_length(s);
    require_not_nan(u, "ArcLengthTable::parameter_at_length is NaN");
    if (u < table.u_begin() || u > table.u_end()) fail("parameter_at_length outside [u_begin, u_end]", s);
    // u(s) is monotone by construction with the adaptive method (Fritsch–Carlson limited slopes).
    if (!std::isnan(s) && table.options().method == anim::ArcLengthMethod::adaptive && u < previous_u)
      fail("adaptive u(s) decreases", s);
    if (!std::isnan(s)) previous_u = u;
    const double back = table.length_at_parameter(u);
    require_not_nan(back, "ArcLengthTable::length_at_parameter is NaN");
    if (back < 0.0 || back > length) fail("length_at_parameter outside [0, length]", u);
  }
  for (double u : {table.u_begin(), table.u_end(), nan, infinity, -infinity, in.number()})
    require_not_nan(table.length_at_parameter(u), "ArcLengthTable::length_at_parameter is NaN");
}

void fuzz_path_and_arc_length(FuzzInput& in) {
  std::optional<anim::Path> path;
  try {
    path.emplace(make_path(in));
  } catch (const std::invalid_argument&) {
    return;
  }
  check_path_evaluation(in, *path);
  std::optional<anim::ArcLengthTable> table;
  try {
    table.emplace(measured(*path), boundaries(*path), arc_length_options(in));
  } catch (const std::invalid_argument&) {
    return;
  }
  check_arc_length_table(in, *table);
  // Moving points and re-measuring only what changed keeps the table valid.
  for (int edits = in.integer(0, 4); edits > 0 && !in.empty(); --edits) {
    try {
      const anim::SegmentRange changed = path->set_point(in.integer<std::size_t>(0, path->point_count()), point(in));
      check_path_evaluation(in, *path);
      if (!changed.empty()) {
        if (changed.last >= path->segment_count()) fail("Path::set_point range past the last segment");
        table->remeasure(measured(*path), changed.first, changed.last);
      }
    } catch (const std::invalid_argument&) {}
    check_arc_length_table(in, *table);
  }
}

anim::FrameInterval frame_interval(FuzzInput& in) {
  if (in.integer(0, 7) == 0) return {in.number(), in.number()};
  const double start = in.ordinary();
  return {start, start + (in.integer(0, 7) == 0 ? 0.0 : in.step())};
}

anim::DistanceTiming make_distance_timing(FuzzInput& in) {
  switch (in.integer(0, 4)) {
    case 0: return anim::DistanceTiming::constant_speed(frame_interval(in));
    case 1: return anim::DistanceTiming::sine_ease(frame_interval(in));
    case 2: {
      const anim::FrameInterval frames = frame_interval(in);
      const bool plain = in.integer(0, 7) != 0;
      const double k1 = plain ? in.integer(0, 16) / 16.0 : in.number();
      const double k2 = plain ? std::min(1.0, k1 + in.integer(0, 16) / 16.0) : in.number();
      return anim::DistanceTiming::acceleration_ease(frames, k1, k2);
    }
    case 3: {
      const std::size_t count = in.integer<std::size_t>(0, 8);
      const bool sorted = in.integer(0, 7) != 0;
      const std::vector<double> times = increasing_numbers(in, count, sorted);
      const auto unit = in.choice<anim::DistanceUnit>(2);
      std::vector<anim::DistanceKnot> knots;
      double distance = 0.0;
      for (double t : times) {
        if (sorted) {
          distance += in.integer(0, 4) == 0 ? 0.0 : in.step() * 0.1;
          if (unit == anim::DistanceUnit::fraction_of_length) distance = std::min(distance, 1.0);
        } else {
          distance = in.number();
        }
        knots.push_back({t, distance});
      }
      return anim::DistanceTiming::distance_curve(knots, unit);
    }
    default: return anim::DistanceTiming::parametric(frame_interval(in));
  }
}

void check_distance_timing(FuzzInput& in, const anim::DistanceTiming& timing, double path_length) {
  const anim::FrameInterval frames = timing.frames();
  std::vector<double> times = probe_times(in, {frames.start, frames.end});
  if (const anim::Curve* curve = timing.distance_curve()) {
    for (const anim::Knot& k : curve->knots()) times.push_back(k.time);
    for (std::size_t i = 0; i + 1 < curve->size(); ++i)
      for (int j = 1; j < 8; ++j)
        times.push_back(std::lerp(curve->knots()[i].time, curve->knots()[i + 1].time, j / 8.0));
  }
  std::sort(times.begin(), times.end(), [](double a, double b) { return std::isnan(b) ? !std::isnan(a) : a < b; });
  double previous = 0.0;
  for (double t : times) {
    const double progress = timing.progress(t, path_length);
    require_not_nan(progress, "DistanceTiming::progress is NaN");
    if (progress < 0.0 || progress > 1.0) fail("DistanceTiming::progress outside [0, 1]", progress);
    // Every kind moves forward only: distance curves are monotone (Fritsch–Carlson), eases too.
    if (!std::isnan(t)) {
      if (progress < previous - 1e-12) fail("DistanceTiming::progress decreases", t);
      previous = progress;
    }
  }
}

double path_length(FuzzInput& in) {
  switch (in.integer(0, 5)) {
    case 0: return 0.0;
    case 1: return std::abs(in.number());
    case 2: return std::numeric_limits<double>::max();
    default: return std::abs(in.ordinary());
  }
}

void fuzz_distance_timing(FuzzInput& in) {
  try {
    const anim::DistanceTiming timing = make_distance_timing(in);
    check_distance_timing(in, timing, path_length(in));
  } catch (const std::invalid_argument&) {}
}

void fuzz_position_motion(FuzzInput& in) {
  std::optional<anim::PositionMotion> motion;
  try {
    anim::Path path = make_path(in);
    anim::DistanceTiming timing = make_distance_timing(in);
    motion.emplace(std::move(path), std::move(timing), arc_length_options(in));
  } catch (const std::invalid_argument&) {
    return;
  }
  const anim::FrameInterval frames = motion->timing().frames();
  for (double t : probe_times(in, {frames.start, frames.end})) {
    require_not_nan(motion->position(t), "PositionMotion::position is NaN");
    require_not_nan(motion->u_at_time(t), "PositionMotion::u_at_time is NaN");
    require_not_nan(motion->s_at_time(t), "PositionMotion::s_at_time is NaN");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  switch (in.integer(0, 4)) {
    case 0: fuzz_curve(in); break;
    case 1: fuzz_curve_from_values(in); break;
    case 2: fuzz_path_and_arc_length(in); break;
    case 3: fuzz_distance_timing(in); break;
    case 4: fuzz_position_motion(in); break;
  }
  return 0;
}
