#include "motion_reader.h"

#include <stdexcept>
#include <vector>

#include <fmt/core.h>

#include "pace/anim/arc_length.h"
#include "pace/anim/curve_names.h"
#include "pace/anim/distance_timing.h"
#include "pace/scene/scene_limits.h"

namespace pace::scene {
namespace {

std::vector<glm::dvec3> read_points(const JsonValue& value, std::size_t min_count) {
  std::vector<glm::dvec3> points;
  for (const JsonValue& point : value.elements(min_count)) points.push_back(point.vec3());
  return points;
}

anim::ArcLengthOptions read_arc_length(const std::optional<JsonValue>& value) {
  anim::ArcLengthOptions options;
  if (!value) return options;
  JsonObject object(*value);
  const std::string adaptive(anim::arc_length_method_name(anim::ArcLengthMethod::adaptive));
  const std::string chords(anim::arc_length_method_name(anim::ArcLengthMethod::chords));
  options.method = anim::arc_length_method_from_name(object.choice_or("method", {adaptive, chords}, adaptive));
  if (const auto tolerance = object.optional("tolerance")) {
    options.relative_tolerance =
        tolerance->number_in(scene_limits::min_arc_length_tolerance, scene_limits::max_arc_length_tolerance);
  }
  if (const auto count = object.optional("chords"))
    options.chords_per_segment = count->integer_in(1, scene_limits::max_chords_per_segment);
  object.finish();
  return options;
}

// The frame interval a timing spans: its own "frames", or the scene's range.
anim::FrameInterval read_interval(JsonObject& timing, const MotionContext& context) {
  const auto frames = timing.optional("frames");
  if (!frames) return {static_cast<double>(context.frame_start), static_cast<double>(context.frame_end)};
  JsonObject range(*frames);
  const double start = range.required("start").number();
  const JsonValue end_value = range.required("end");
  const double end = end_value.number();
  if (end < start) end_value.fail(fmt::format("expected an end frame ≥ the start frame {}, got {}", start, end));
  range.finish();
  return {start, end};
}

// Fractions of the interval spent speeding up and slowing down: 0 ≤ ease_in, ease_out and their
// sum ≤ 1. Parent's k1 is ease_in, k2 is 1 − ease_out.
anim::DistanceTiming read_acceleration_ease(JsonObject& timing, anim::FrameInterval frames) {
  const auto ease_in_value = timing.optional("ease_in");
  const auto ease_out_value = timing.optional("ease_out");
  const double ease_in = ease_in_value ? ease_in_value->number_in(0, 1) : anim::default_ease_fraction;
  const double ease_out = ease_out_value ? ease_out_value->number_in(0, 1) : anim::default_ease_fraction;
  if (ease_in + ease_out > 1) {
    (ease_out_value ? *ease_out_value : timing.value())
        .fail(
            fmt::format("expected ease_in + ease_out ≤ 1 (fractions of the interval), got {} + {}", ease_in, ease_out));
  }
  return anim::DistanceTiming::acceleration_ease(frames, ease_in, 1 - ease_out);
}

anim::DistanceTiming read_distance_curve(JsonObject& timing) {
  const bool absolute = timing.choice_or("distance", {"fraction", "absolute"}, "fraction") == "absolute";
  const JsonValue knots_value = timing.required("knots");
  std::vector<anim::DistanceKnot> knots;
  std::vector<double> times;
  for (const JsonValue& knot : knots_value.elements(1)) {
    const auto parts = knot.elements();
    if (parts.size() != 2) knot.fail("expected a knot [frame, distance]");
    knots.push_back({parts[0].number(), parts[1].number()});
    times.push_back(knots.back().time);
    check_spacing(knot, times, "knot");
  }
  try {
    return anim::DistanceTiming::distance_curve(
        knots, absolute ? anim::DistanceUnit::absolute : anim::DistanceUnit::fraction_of_length);
  } catch (const std::invalid_argument& e) {
    knots_value.fail(e.what());
  }
}

std::string kind_name(anim::DistanceTimingKind kind) { return std::string(anim::distance_timing_kind_name(kind)); }

anim::DistanceTiming read_distance_timing(const JsonValue& value, const MotionContext& context) {
  using Kind = anim::DistanceTimingKind;
  JsonObject timing(value);
  // anim::timing_type_names: the kinds' names, the two eases grouped under one type:
  // {"type": "ease-in-out", "ease": "sine" | "constant-acceleration"}.
  const std::string type = timing.required("type").choice(
      std::vector<std::string>(anim::timing_type_names.begin(), anim::timing_type_names.end()));
  anim::DistanceTiming result;
  if (type == kind_name(Kind::distance_curve)) {
    result = read_distance_curve(timing);
  } else {
    const anim::FrameInterval frames = read_interval(timing, context);
    if (type == kind_name(Kind::constant_speed)) {
      result = anim::DistanceTiming::constant_speed(frames);
    } else if (type == kind_name(Kind::parametric)) {
      result = anim::DistanceTiming::parametric(frames);
    } else if (timing.choice_or("ease", std::vector<std::string>(anim::ease_names.begin(), anim::ease_names.end()),
                                kind_name(Kind::sine_ease)) == kind_name(Kind::sine_ease)) {
      result = anim::DistanceTiming::sine_ease(frames);
    } else {
      result = read_acceleration_ease(timing, frames);
    }
  }
  timing.finish();
  return result;
}

}  // namespace

anim::Path read_path(const JsonValue& value) {
  JsonObject object(value);
  const std::string type = object.required("type").choice(  // anim::path_type_names: one definition of the words
      std::vector<std::string>(anim::path_type_names.begin(), anim::path_type_names.end()));
  const JsonValue points_value = object.required("points");
  std::vector<glm::dvec3> points = read_points(points_value, type == "bspline" ? 4 : 2);
  bool all_same = true;
  for (const glm::dvec3& p : points) all_same = all_same && p == points.front();
  if (all_same)
    points_value.fail("all points are the same; expected a path that moves (or a fixed [x, y, z] position)");
  std::vector<double> params;
  if (type != "bspline") {
    if (const auto params_value = object.optional("params")) {
      for (const JsonValue& u : params_value->elements()) {
        params.push_back(u.number());
        check_spacing(u, params, "parameter");
      }
      if (params.size() != points.size()) {
        params_value->fail(fmt::format("expected one parameter per point ({}), got {}", points.size(), params.size()));
      }
    }
  }
  std::vector<glm::dvec3> tangents;
  if (type == "hermite") {
    const JsonValue tangents_value = object.required("tangents");
    tangents = read_points(tangents_value, 0);
    if (tangents.size() != points.size()) {
      tangents_value.fail(fmt::format("expected one tangent per point ({}), got {}", points.size(), tangents.size()));
    }
  }
  object.finish();
  try {
    if (type == "catmull-rom") return anim::Path::catmull_rom(std::move(points), std::move(params));
    if (type == "hermite") return anim::Path::hermite(std::move(points), std::move(tangents), std::move(params));
    return anim::Path::bspline(std::move(points));
  } catch (const std::invalid_argument& e) {
    points_value.fail(e.what());
  }
}

PointMotion read_point_motion(const JsonValue& value, const MotionContext& context) {
  if (value.is_array() && value.json().size() == 3 && value.json()[0].is_number()) return value.vec3();
  if (value.is_object() && value.json().contains("path")) {
    JsonObject object(value);
    anim::Path path = read_path(object.required("path"));
    const anim::ArcLengthOptions arc_length = read_arc_length(object.optional("arc_length"));
    const auto timing_value = object.optional("timing");
    anim::DistanceTiming timing = timing_value
                                      ? read_distance_timing(*timing_value, context)
                                      : anim::DistanceTiming::constant_speed({static_cast<double>(context.frame_start),
                                                                              static_cast<double>(context.frame_end)});
    object.finish();
    return anim::PositionMotion(std::move(path), std::move(timing), arc_length);
  }
  return read_vec3_channel(value, context.timings, false);
}

}  // namespace pace::scene
