#include "channel_reader.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

#include <fmt/core.h>

#include "pace/anim/curve_names.h"
#include "pace/scene/scene_limits.h"

namespace pace::scene {
namespace {

// The scene format's words for these enums, one definition in anim (curve_names.h).
template <std::size_t N>
std::vector<std::string> words_of(const std::array<std::string_view, N>& names) {
  return {names.begin(), names.end()};
}
const std::vector<std::string> slope_rule_names = words_of(anim::slope_rule_names);
const std::vector<std::string> interpolation_names = words_of(anim::interpolation_names);
const std::vector<std::string> extrapolation_names = words_of(anim::extrapolation_names);

// The enum value of a word read with choice() from `names` (in the enum's order).
template <class Enum>
Enum enum_of(const std::string& word, const std::vector<std::string>& names) {
  return static_cast<Enum>(std::find(names.begin(), names.end(), word) - names.begin());
}

anim::SlopeRule slope_rule(const std::string& name) { return enum_of<anim::SlopeRule>(name, slope_rule_names); }

anim::Interpolation interpolation(const std::string& name) {
  return enum_of<anim::Interpolation>(name, interpolation_names);
}

// The options shared by every curve object, scalar or vector.
struct CurveStyle {
  anim::SlopeRule rule = anim::SlopeRule::catmull_rom;
  anim::Interpolation interpolation = anim::Interpolation::hermite;
  anim::Extrapolation extrapolation = anim::Extrapolation::held;
};

CurveStyle read_curve_style(JsonObject& object) {
  CurveStyle style;
  style.rule = slope_rule(object.choice_or("slopes", slope_rule_names, "catmull-rom"));
  style.interpolation = interpolation(object.choice_or("interpolation", interpolation_names, "hermite"));
  style.extrapolation =
      enum_of<anim::Extrapolation>(object.choice_or("extrapolation", extrapolation_names, "held"), extrapolation_names);
  return style;
}

// One knot: [u, value], [u, value, slope], or {"u", "value", "slope" | "in_slope" + "out_slope",
// "interpolation"}. `read_value` reads the value (a number, or one component of a vector).
template <class ReadValue, class ReadSlope>
anim::Knot read_knot(const JsonValue& value, const CurveStyle& style, ReadValue read_value, ReadSlope read_slope) {
  anim::Knot knot;
  knot.rule = style.rule;
  knot.interpolation = style.interpolation;
  if (value.is_array()) {
    const auto parts = value.elements();
    if (parts.size() < 2 || parts.size() > 3) value.fail("expected a knot [u, value] or [u, value, slope]");
    knot.time = parts[0].number();
    knot.value = read_value(parts[1]);
    if (parts.size() == 3) {
      knot.in_slope = knot.out_slope = read_slope(parts[2]);
      knot.rule = anim::SlopeRule::user;
    }
    return knot;
  }
  JsonObject object(value);
  knot.time = object.required("u").number();
  knot.value = read_value(object.required("value"));
  if (const auto slope = object.optional("slope")) {
    knot.in_slope = knot.out_slope = read_slope(*slope);
    knot.rule = anim::SlopeRule::user;
  }
  const auto in = object.optional("in_slope");
  const auto out = object.optional("out_slope");
  if (in || out) {
    if (!in || !out) object.value().fail("expected both \"in_slope\" and \"out_slope\" (or one \"slope\")");
    knot.in_slope = read_slope(*in);
    knot.out_slope = read_slope(*out);
    knot.rule = anim::SlopeRule::user;
    knot.broken = knot.in_slope != knot.out_slope;
  }
  if (const auto shape = object.optional("interpolation"))
    knot.interpolation = interpolation(shape->choice(interpolation_names));
  object.finish();
  return knot;
}

// Builds a curve, turning anim's std::invalid_argument (which names the knot) into a scene error.
anim::Curve make_curve(const JsonValue& knots_value, std::vector<anim::Knot> knots, const CurveStyle& style) {
  try {
    return anim::Curve(std::move(knots), style.extrapolation, style.extrapolation);
  } catch (const std::invalid_argument& e) {
    knots_value.fail(e.what());
  }
}

}  // namespace

void check_spacing(const JsonValue& value, const std::vector<double>& times, const char* what) {
  using scene_limits::min_knot_spacing;
  const std::size_t n = times.size();
  // Equal or decreasing times are left to anim, which names both knots.
  if (n < 2 || times[n - 1] - times[n - 2] >= min_knot_spacing || times[n - 1] <= times[n - 2]) return;
  // The numbers as written ({} is the shortest text that reads back the same), not their difference
  // rounded, which could print as the limit itself.
  value.fail(fmt::format("{} {} at {} is less than {:g} after the one before, at {}", what, n - 1, times[n - 1],
                         min_knot_spacing, times[n - 2]));
}

std::string read_timing_name(JsonObject& object, const TimingNames& timings) {
  const auto value = object.optional("timing");
  if (!value) return {};
  const std::string name = value->string();
  if (!timings.count(name)) {
    std::vector<std::string> names;
    for (const auto& [known, unused] : timings) names.push_back(known);
    const auto suggestion = base::closest_match(name, names);
    value->fail(fmt::format("no timing curve named \"{}\" in \"timings\"{}", name,
                            suggestion ? fmt::format(" (did you mean \"{}\"?)", *suggestion) : ""));
  }
  return name;
}

anim::Curve read_curve(const JsonValue& value) {
  JsonObject object(value);
  const CurveStyle style = read_curve_style(object);
  const JsonValue knots_value = object.required("knots");
  std::vector<anim::Knot> knots;
  std::vector<double> times;
  for (const JsonValue& knot : knots_value.elements(1)) {
    knots.push_back(read_knot(
        knot, style, [](const JsonValue& v) { return v.number(); }, [](const JsonValue& v) { return v.number(); }));
    times.push_back(knots.back().time);
    check_spacing(knot, times, "knot");
  }
  object.has("timing");  // read by the channel that owns the curve
  object.finish();
  return make_curve(knots_value, std::move(knots), style);
}

anim::ScalarChannel read_scalar_channel(const JsonValue& value, const TimingNames& timings) {
  if (value.is_number()) return anim::ScalarChannel(value.number());
  if (!value.is_object()) value.fail("expected a number or a curve object {\"knots\": [...]}");
  JsonObject object(value);
  std::string timing = read_timing_name(object, timings);
  return anim::ScalarChannel(read_curve(value), std::move(timing));
}

anim::Vec3Channel read_vec3_channel(const JsonValue& value, const TimingNames& timings, bool is_color) {
  const auto read_component = [&](const JsonValue& v) {
    const double x = v.number();
    if (is_color && x < 0) v.fail(fmt::format("expected a colour component ≥ 0, got {}", x));
    return x;
  };
  if (value.is_array()) {
    const auto parts = value.elements();
    if (parts.size() != 3) value.fail(fmt::format("expected three components [x, y, z], got {}", parts.size()));
    if (parts[0].is_number() && parts[1].is_number() && parts[2].is_number()) {
      return anim::Vec3Channel(
          glm::dvec3{read_component(parts[0]), read_component(parts[1]), read_component(parts[2])});
    }
    return anim::Vec3Channel(read_scalar_channel(parts[0], timings), read_scalar_channel(parts[1], timings),
                             read_scalar_channel(parts[2], timings));
  }
  if (!value.is_object()) value.fail("expected [x, y, z] or a curve object {\"knots\": [[u, [x, y, z]], ...]}");

  // A curve object whose knot values are vectors: three curves with the same knot times.
  JsonObject object(value);
  const CurveStyle style = read_curve_style(object);
  std::string timing = read_timing_name(object, timings);
  const JsonValue knots_value = object.required("knots");
  std::array<std::vector<anim::Knot>, 3> knots;
  std::vector<double> times;
  for (const JsonValue& knot : knots_value.elements(1)) {
    for (int axis = 0; axis < 3; ++axis) {
      const auto component = [&](const JsonValue& v) {
        if (!v.is_array() || v.json().size() != 3) v.fail("expected three components [x, y, z]");
        return read_component(v.element(static_cast<std::size_t>(axis)));
      };
      const auto slope = [&](const JsonValue& v) {
        if (!v.is_array() || v.json().size() != 3) v.fail("expected three slopes [x, y, z]");
        return v.element(static_cast<std::size_t>(axis)).number();
      };
      knots[static_cast<std::size_t>(axis)].push_back(read_knot(knot, style, component, slope));
    }
    times.push_back(knots[0].back().time);
    check_spacing(knot, times, "knot");
  }
  object.finish();
  return anim::Vec3Channel(anim::ScalarChannel(make_curve(knots_value, std::move(knots[0]), style)),
                           anim::ScalarChannel(make_curve(knots_value, std::move(knots[1]), style)),
                           anim::ScalarChannel(make_curve(knots_value, std::move(knots[2]), style)), std::move(timing));
}

anim::RotationChannel read_rotation(const JsonValue& value, const TimingNames& timings) {
  JsonObject object(value);
  const std::string type = object.required("type").choice({"hinge", "euler"});
  std::string timing = read_timing_name(object, timings);
  if (type == "hinge") {
    const JsonValue axis_value = object.required("axis");
    const glm::dvec3 axis = axis_value.vec3();
    if (axis == glm::dvec3(0.0)) axis_value.fail("expected a non-zero axis");
    anim::ScalarChannel angle = read_scalar_channel(object.required("angle"), timings);
    object.finish();
    return anim::HingeRotation(axis, std::move(angle), std::move(timing));
  }
  const JsonValue order_value = object.required("order");
  const std::string order = order_value.string();
  const JsonValue angles_value = object.required("angles");
  std::vector<anim::ScalarChannel> angles;
  for (const JsonValue& angle : angles_value.elements(2)) angles.push_back(read_scalar_channel(angle, timings));
  object.finish();
  try {
    return anim::EulerRotation(order, std::move(angles), std::move(timing));
  } catch (const std::invalid_argument& e) {
    order_value.fail(fmt::format("{} (expected 2 or 3 of the axes X, Y, Z, one angle each)", e.what()));
  }
}

}  // namespace pace::scene
