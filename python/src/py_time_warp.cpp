// pace.anim.TimeWarp: the warp w(t) = τ(s(t)) of motion known by samples (anim/time_warp.h), so
// that a caller holding positions only (the Blender add-on, from matrix_world) retimes by distance
// with anim's arc length and pace retime's timing words, never its own copy of them.

#include <fmt/core.h>

#include "pace/anim/time_warp.h"
#include "pace/export/retime_timing.h"
#include "py_pace.h"

namespace pace::python {
namespace {

anim::Side side_named(const std::string& word) {
  static const std::array<std::string_view, 2> sides{"left", "right"};
  return choice_index("TimeWarp.rate: side", word, sides) == 0 ? anim::Side::left : anim::Side::right;
}

anim::TimeWarp make_time_warp(const py::object& times_input, const py::object& positions_input,
                              const std::string& timing, const py::object& ease, const py::object& ease_in,
                              const py::object& ease_out, const py::object& knots) {
  std::vector<double> times = numbers_from(times_input, "TimeWarp: times");
  std::vector<glm::dvec3> positions = points_from(positions_input, "TimeWarp: positions");
  if (times.size() != positions.size())
    throw base::InputError(fmt::format("TimeWarp: {} times and {} positions: expected one time per position",
                                       times.size(), positions.size()));
  if (times.size() < 2) throw base::InputError("TimeWarp: times: expected at least two samples");
  py::dict keys;
  for (const auto& [name, value] : {std::pair{"ease", &ease}, std::pair{"ease_in", &ease_in},
                                    std::pair{"ease_out", &ease_out}, std::pair{"knots", &knots}}) {
    if (!value->is_none()) keys[name] = *value;
  }
  const exporter::RetimeTiming words = retime_timing_from_keywords(timing, keys);
  const anim::FrameInterval frames{times.front(), times.back()};
  py::gil_scoped_release unlocked;
  return built_from_arguments("TimeWarp", [&] {
    return anim::TimeWarp(anim::trajectory_through_samples(std::move(times), std::move(positions)),
                          exporter::retime_timing_over(words, frames));
  });
}

}  // namespace

void register_time_warp(py::module_& anim) {
  py::class_<anim::TimeWarp>(anim, "TimeWarp", R"(A retime by distance of motion known by samples: w(t) = tau(s(t)).

times: (N,) increasing sample times tau, in frames (sub-frames welcome: the trajectory is the
Catmull-Rom curve through the samples with these times as parameters); positions: (N, 3) world
positions there, scene units. The timing is pace retime's: timing "constant-speed",
"ease-in-out" (ease "sine" or "constant-acceleration" with ease_in / ease_out fractions of the
frames, 0.25 each by default), "distance-time" (knots [(frame, fraction of the length), ...], the
first at times[0], the last at times[-1]) or "parametric", over the frames [times[0], times[-1]].
A trajectory that does not move raises pace.InputError.)")
      .def(py::init(&make_time_warp), py::arg("times"), py::arg("positions"),
           py::arg("timing") = std::string(anim::distance_timing_kind_names[0]), py::arg("ease") = py::none(),
           py::arg("ease_in") = py::none(), py::arg("ease_out") = py::none(), py::arg("knots") = py::none())
      .def(
          "warp",
          [](const anim::TimeWarp& self, const py::object& t) {
            return map_scalar(t, [&](double v) { return self.warp(v); });
          },
          py::arg("t"), "w(t): the original time (frames) to show at time t (frames), in [times[0], times[-1]]")
      .def(
          "rate",
          [](const anim::TimeWarp& self, const py::object& t, const std::string& side) {
            const anim::Side limit = side_named(side);
            return map_scalar(t, [&](double v) { return self.warp_rate(v, limit); });
          },
          py::arg("t"), py::arg("side") = "right",
          "w'(t): original frames per frame at t; side \"left\" or \"right\" picks the one-sided limit at a kink")
      .def(
          "distance",
          [](const anim::TimeWarp& self, const py::object& t) {
            return map_scalar(t, [&](double v) { return self.distance(v); });
          },
          py::arg("t"), "s(t): distance along the trajectory at time t (frames), scene units")
      .def_property_readonly("length", &anim::TimeWarp::length, "the trajectory's arc length, scene units")
      .def_property_readonly("start", &anim::TimeWarp::original_start, "times[0], frames")
      .def_property_readonly("end", &anim::TimeWarp::original_end, "times[-1], frames");
}

}  // namespace pace::python
