// The extension module pace._pace, which pace/__init__.py re-exports: the version, the error
// translation, pace.anim and the scene, measure and retime functions, each from its own file.

#include "py_pace.h"

PYBIND11_MODULE(_pace, module) {
  using namespace pace::python;
  module.doc() = "pace, the motion preview renderer: curves, scenes, speed, renders and retiming";
  module.attr("__version__") = PACE_VERSION;  // the number `pace --version` prints
  register_errors(module);
  py::module_ anim = module.def_submodule(
      "anim", "Motion curves: paths x(u), scalar curves v(t), timings by distance s(t) (docs/scene-format.md)");
  register_path(anim);
  register_curve(anim);
  register_distance_timing(anim);
  register_time_warp(anim);
  register_scene(module);
  register_measure_positions(module);
  register_speed_from_frames(module);
  register_retime(module);
}
