// pace.anim.DistanceTiming: how far along a path of a given length an object is at time t, s(t),
// as a scene file's "timing" (docs/scene-format.md).

#include <fmt/core.h>

#include "pace/anim/distance_timing.h"
#include "py_pace.h"

namespace pace::python {
namespace {

using Kind = anim::DistanceTimingKind;

constexpr std::array<std::string_view, 2> distance_units{"fraction", "absolute"};

struct PyDistanceTiming {
  anim::DistanceTiming timing;
  double length = 0;  // scene units
};

anim::FrameInterval interval_from(const py::object& frames) {
  if (frames.is_none()) throw base::InputError("DistanceTiming: frames: expected (start, end), in frames");
  const std::vector<double> bounds = numbers_from(frames, "DistanceTiming: frames");
  if (bounds.size() != 2) throw base::InputError("DistanceTiming: frames: expected (start, end)");
  anim::FrameInterval interval{bounds[0], bounds[1]};
  built_from_arguments("DistanceTiming: frames", [&] { interval.validate(); });
  return interval;
}

PyDistanceTiming make_timing(const std::string& type, const py::object& frames, double length, const py::object& knots,
                             const py::object& ease, const py::object& ease_in, const py::object& ease_out,
                             const std::string& distance) {
  if (!(length >= 0 && length < anim::max_magnitude))
    throw base::InputError(fmt::format("DistanceTiming: length {}: expected a length ≥ 0 (scene units)", length));
  const std::size_t kind = choice_index("DistanceTiming: type", type, anim::timing_type_names);
  const bool acceleration = kind == 1 && !ease.is_none() &&
                            choice_index("DistanceTiming: ease", ease.cast<std::string>(), anim::ease_names) == 1;
  if (!ease.is_none() && kind != 1) throw base::InputError("DistanceTiming: ease: only for type \"ease-in-out\"");
  if ((!ease_in.is_none() || !ease_out.is_none()) && !acceleration)
    throw base::InputError("DistanceTiming: ease_in/ease_out: only for ease \"constant-acceleration\"");
  if (!knots.is_none() && kind != 2) throw base::InputError("DistanceTiming: knots: only for type \"distance-time\"");
  PyDistanceTiming result{{}, length};
  if (kind == 2) {
    if (knots.is_none()) throw base::InputError("DistanceTiming: knots: type \"distance-time\" needs them");
    const DoubleArray array = DoubleArray::ensure(knots);
    if (!array || array.ndim() != 2 || array.shape(1) != 2)
      throw base::InputError("DistanceTiming: knots: expected [(frame, distance), ...]");
    std::vector<anim::DistanceKnot> list(static_cast<std::size_t>(array.shape(0)));
    for (std::size_t i = 0; i < list.size(); ++i) list[i] = {array.data()[2 * i], array.data()[2 * i + 1]};
    const auto unit =
        static_cast<anim::DistanceUnit>(choice_index("DistanceTiming: distance", distance, distance_units));
    result.timing =
        built_from_arguments("DistanceTiming", [&] { return anim::DistanceTiming::distance_curve(list, unit); });
    return result;
  }
  const anim::FrameInterval interval = interval_from(frames);
  result.timing = built_from_arguments("DistanceTiming", [&] {
    if (kind == 0) return anim::DistanceTiming::constant_speed(interval);
    if (kind == 3) return anim::DistanceTiming::parametric(interval);
    if (!acceleration) return anim::DistanceTiming::sine_ease(interval);
    const double in = ease_in.is_none() ? anim::default_ease_fraction : ease_in.cast<double>();
    const double out = ease_out.is_none() ? anim::default_ease_fraction : ease_out.cast<double>();
    if (!(in >= 0 && out >= 0 && in + out <= 1))
      throw base::InputError(
          fmt::format("DistanceTiming: ease_in {}, ease_out {}: expected fractions ≥ 0 with "
                      "ease_in + ease_out ≤ 1",
                      in, out));
    return anim::DistanceTiming::acceleration_ease(interval, in, 1.0 - out);
  });
  return result;
}

}  // namespace

void register_distance_timing(py::module_& anim) {
  py::class_<PyDistanceTiming>(anim, "DistanceTiming", R"(Timing by distance s(t) along a path of `length` scene units.

type: "constant-speed", "ease-in-out" (ease "sine", the default, or "constant-acceleration" with
ease_in / ease_out fractions of the interval, 0.25 each by default, sum <= 1), "distance-time"
(knots [(frame, distance), ...], distance a "fraction" of the length or "absolute" scene units;
never decreasing, interpolated monotonically; the interval is the first to the last knot) or
"parametric" (the naive mapping: its distance is the fraction of the parameter range times the
length). frames: (start, end), the interval in frames; outside it the timing holds.)")
      .def(py::init(&make_timing), py::arg("type"), py::arg("frames") = py::none(), py::arg("length") = 1.0,
           py::arg("knots") = py::none(), py::arg("ease") = py::none(), py::arg("ease_in") = py::none(),
           py::arg("ease_out") = py::none(), py::arg("distance") = "fraction")
      .def(
          "distance",
          [](const PyDistanceTiming& self, const py::object& t) {
            return map_scalar(t, [&](double v) { return self.length * self.timing.progress(v, self.length); });
          },
          py::arg("t"), "s(t): distance along the path at time t (frames), scene units")
      .def_readonly("length", &PyDistanceTiming::length, "the path length, scene units");
}

}  // namespace pace::python
