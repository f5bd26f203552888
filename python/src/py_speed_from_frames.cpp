// pace.speed_from_frames: an object's speed measured from rendered EXR frames' Cryptomatte mattes,
// as `pace speed --from-frames` measures it (pace_measure's frame_matte_speed.h).

#include <optional>

#include "pace/measure/frame_matte_speed.h"
#include "py_pace.h"

namespace pace::python {
namespace {

py::dict speed_from_frames(const std::string& pattern, const std::string& object,
                           const std::optional<std::string>& frames, std::optional<double> fps) {
  measure::FramesSpeed measured;
  {
    py::gil_scoped_release unlocked;
    measured = measure::measure_frames_speed(pattern, frames.value_or(""), {object}, fps);
  }
  return speed_dict(measured.objects.front());
}

}  // namespace

void register_speed_from_frames(py::module_& module) {
  module.def("speed_from_frames", &speed_from_frames, py::arg("pattern"), py::arg("object"),
             py::arg("frames") = py::none(), py::arg("fps") = py::none(),
             R"(An object's speed measured from rendered EXR frames, as `pace speed --from-frames` measures it.

pattern: the frames' file pattern ("out/shot.####.exr"); object: a name of their Cryptomatte
object layer's manifest (pace's CryptoObject or Blender's <ViewLayer>.CryptoObject); frames: a
frame list ("1-48x2"), default every frame on disk; fps: the times' frame rate, default the first
frame's FramesPerSecond, else 24. Per frame the coverage-weighted centre of the object's matte
(screen and position, pixels, x right, y down); steps, speed, s and length in pixels; the summary's
cv is that of the screen steps. The same dict as one object of Scene.speed().)");
}

}  // namespace pace::python
