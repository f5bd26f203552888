// pace.measure_positions: world positions sampled elsewhere (Blender's matrix_world per frame)
// measured by pace_measure's own step loop, as `pace speed` measures a glTF node.

#include "pace/image/image_output.h"
#include "pace/measure/position_speed.h"
#include "py_pace.h"

namespace pace::python {
namespace {

py::dict measure_positions(const py::object& frames_input, const py::object& positions_input, double fps) {
  const std::vector<double> numbers = numbers_from(frames_input, "frames");
  std::vector<int> frames;
  for (std::size_t k = 0; k < numbers.size(); ++k) {
    const double frame = numbers[k];
    if (!(std::abs(frame) <= 1e9) || frame != std::floor(frame))
      throw base::InputError("frames[" + std::to_string(k) + "]: expected a whole frame");
    frames.push_back(static_cast<int>(frame));
  }
  const std::vector<glm::dvec3> positions = points_from(positions_input, "positions");
  measure::ObjectSpeed measured;
  {
    py::gil_scoped_release unlocked;
    measured = measure::measure_positions(frames, positions, fps);
  }
  return speed_dict(measured);
}

}  // namespace

void register_measure_positions(py::module_& module) {
  module.def("measure_positions", &measure_positions, py::arg("frames"), py::arg("positions"),
             py::arg("fps") = image::default_fps,
             R"(World positions sampled per frame, measured as `pace speed` measures a glTF node.

frames: (N,) whole frames, increasing; positions: (N, 3) world positions, scene units; fps gives
the times (seconds). Steps are the chords between successive frames; the result is the dict
Scene.speed() gives for one object (arrays per frame, length, summary {mean_step, cv,
max_deviation, max_deviation_frames}; cv is the population standard deviation of the steps'
speeds over their mean).)");
}

}  // namespace pace::python
