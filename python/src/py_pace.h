#pragma once
// What every binding file of the module shares: the NumPy <-> GLM conversions, the one loop that
// maps an evaluator over an array (GIL released, in parallel), and the declarations of each
// binding file's registration function (py_module.cpp calls them in order).

#include <array>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <glm/glm.hpp>

#include <nlohmann/json.hpp>

#include "pace/anim/distance_timing.h"
#include "pace/base/input_error.h"
#include "pace/measure/speed_samples.h"

namespace pace::exporter {
struct RetimeTiming;
}

namespace pace::python {

namespace py = pybind11;

// Arrays of doubles as the module reads them: C order, any numeric input converted.
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Calls body(i) for i in [0, count): in parallel for large counts, on the caller's thread for
// small ones. body must not touch Python objects (the caller has released the GIL).
void for_each_index(std::size_t count, const std::function<void(std::size_t)>& body);

// f over a float or an array of any shape: a float gives a float, an array an array of the same
// shape. The GIL is released while f runs.
py::object map_scalar(const py::object& input, const std::function<double(double)>& f);
// The same for an evaluator giving a point: a float gives a (3,) array, shape S gives S + (3,).
py::object map_point(const py::object& input, const std::function<glm::dvec3(double)>& f);

// Points given as a list of [x, y, z] or an (N, 3) array; `what` names the argument in errors
// (an InputError: "points: expected an (N, 3) array, got shape (4, 2)").
std::vector<glm::dvec3> points_from(const py::handle& input, const std::string& what);
// A 1-D sequence of numbers; `what` names the argument in errors.
std::vector<double> numbers_from(const py::handle& input, const std::string& what);

// The index of `word` in `names`; otherwise an InputError naming the argument, with a "did you
// mean" and the words it takes: 'type: unknown value "catmul-rom" (did you mean "catmull-rom"?)'.
[[noreturn]] void unknown_choice(const std::string& argument, const std::string& word,
                                 const std::vector<std::string>& names);
template <std::size_t N>
std::size_t choice_index(const std::string& argument, const std::string& word,
                         const std::array<std::string_view, N>& names) {
  for (std::size_t i = 0; i < N; ++i)
    if (word == names[i]) return i;
  unknown_choice(argument, word, std::vector<std::string>(names.begin(), names.end()));
}

// Copies out: (N,) float64, (N, k) float64.
py::array_t<double> array_of(const std::vector<double>& values);
py::array_t<double> array_of(const std::vector<glm::dvec3>& points);
py::array_t<double> array_of(const std::vector<glm::dvec2>& points);

// One measured object as Python reads it: NumPy arrays per frame (frame, time, u, s, position,
// speed, step, screen, screen_step), then `pace speed --json`'s timing, steps, length and summary
// (`reported`: that object's entry of measure::speed_json).
py::dict speed_dict(const measure::ObjectSpeed& object, const nlohmann::json& reported);
py::dict speed_dict(const measure::ObjectSpeed& object);

// pace.retime's and pace.anim.TimeWarp's timing: the word and the keywords ease, ease_in, ease_out
// and knots ([(frame, fraction), ...]) checked by the export library as `pace retime` checks them.
exporter::RetimeTiming retime_timing_from_keywords(const std::string& word, const py::dict& keys);

// Each binding file's part of the module.
void register_errors(py::module_& module);
void register_path(py::module_& anim);
void register_curve(py::module_& anim);
void register_distance_timing(py::module_& anim);
void register_scene(py::module_& module);
void register_measure_positions(py::module_& module);
void register_speed_from_frames(py::module_& module);
void register_retime(py::module_& module);
void register_time_warp(py::module_& anim);

// An anim factory's std::invalid_argument is the caller's bad argument: rethrown as base::InputError
// (pace.InputError in Python) with `what` in front, e.g. "Path: point 2: ...".
template <class Build>
auto built_from_arguments(const std::string& what, Build&& build) -> decltype(build()) {
  try {
    return build();
  } catch (const base::InputError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw base::InputError(what + ": " + e.what());
  }
}

}  // namespace pace::python
