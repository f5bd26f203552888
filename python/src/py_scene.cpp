// pace.load and pace.Scene: a scene file or glTF asset loaded as `pace render` and `pace speed`
// load it, measured through pace_measure and rendered through pace_sequence's one pipeline.

#include <cmath>
#include <limits>
#include <optional>

#include <nlohmann/json.hpp>

#include "pace/measure/speed_report.h"
#include "pace/measure/speed_samples.h"
#include "pace/scene/scene_loader.h"
#include "pace/sequence/frame_render.h"
#include "pace/sequence/render_request.h"
#include "pace/sequence/sequence_render.h"
#include "py_pace.h"

namespace pace::python {
namespace {

struct PyScene {
  sequence::RenderRequest request;  // the scene and its asset options; each render adds its own
  scene::Scene scene;
};

PyScene load(const std::string& path, const py::object& animation, const py::object& fps, const py::object& camera) {
  PyScene result;
  result.request.scene = path;
  if (!animation.is_none()) result.request.asset.animation = py::str(animation);  // a name or an index
  if (!fps.is_none()) result.request.asset.fps = fps.cast<double>();
  if (!camera.is_none()) result.request.asset.camera = camera.cast<std::string>();
  py::gil_scoped_release unlocked;
  result.scene = scene::load_scene(path, result.request.asset);
  return result;
}

py::object python_of(const nlohmann::json& value) {
  if (value.is_object()) {
    py::dict dict;
    for (const auto& [key, item] : value.items()) dict[py::str(key)] = python_of(item);
    return dict;
  }
  if (value.is_array()) {
    py::list list;
    for (const nlohmann::json& item : value) list.append(python_of(item));
    return list;
  }
  if (value.is_string()) return py::str(value.get<std::string>());
  if (value.is_boolean()) return py::bool_(value.get<bool>());
  if (value.is_number_integer()) return py::int_(value.get<long long>());
  if (value.is_number()) return py::float_(value.get<double>());
  return py::none();
}

std::vector<std::string> names_from(const py::object& object) {
  if (object.is_none()) return {};
  if (py::isinstance<py::str>(object)) return {object.cast<std::string>()};
  return object.cast<std::vector<std::string>>();
}

std::string frame_spec(const py::object& frames) {
  if (frames.is_none()) return {};
  if (py::isinstance<py::str>(frames)) return frames.cast<std::string>();
  if (py::isinstance<py::int_>(frames)) return std::to_string(frames.cast<int>());
  std::string spec;
  for (const int frame : frames.cast<std::vector<int>>()) spec += (spec.empty() ? "" : ",") + std::to_string(frame);
  return spec;
}

}  // namespace

py::dict speed_dict(const measure::ObjectSpeed& object, const nlohmann::json& reported) {
  const std::size_t n = object.samples.size();
  std::vector<double> frame(n), time(n), u(n), s(n), speed(n), step(n), screen_step(n);
  std::vector<glm::dvec3> position(n);
  std::vector<glm::dvec2> screen(n);
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < n; ++k) {
    const measure::SpeedSample& sample = object.samples[k];
    frame[k] = sample.frame;
    time[k] = sample.time;
    u[k] = sample.u;
    s[k] = sample.s;
    speed[k] = sample.speed;
    step[k] = sample.step;
    screen_step[k] = sample.screen_step;
    position[k] = sample.position;
    screen[k] = sample.screen.value_or(glm::dvec2(nan));  // NaN: behind the camera
  }
  py::dict result;
  result["frame"] = array_of(frame).attr("astype")("int64");
  result["time"] = array_of(time);
  result["u"] = array_of(u);
  result["s"] = array_of(s);
  result["position"] = array_of(position);
  result["speed"] = array_of(speed);
  result["step"] = array_of(step);
  result["screen"] = array_of(screen);
  result["screen_step"] = array_of(screen_step);
  for (const char* key : {"timing", "steps", "length", "summary"}) result[key] = python_of(reported.at(key));
  return result;
}

py::dict speed_dict(const measure::ObjectSpeed& object) {
  return speed_dict(object, measure::speed_json("", {object})["objects"][0]);
}

namespace {

py::dict speed(const PyScene& self, const py::object& object, const py::object& frames) {
  const std::vector<std::string> names = names_from(object);
  const std::string spec = frame_spec(frames);
  std::vector<measure::ObjectSpeed> measured;
  nlohmann::json reported;
  {
    py::gil_scoped_release unlocked;
    measured = measure::measure_speeds(self.scene, sequence::requested_frames(spec, self.scene), names);
    reported = measure::speed_json(self.request.scene, measured);
  }
  py::dict result;
  for (std::size_t i = 0; i < measured.size(); ++i)
    result[py::str(measured[i].name)] = speed_dict(measured[i], reported["objects"][i]);
  return result;
}

sequence::RenderRequest render_request(const PyScene& self, const py::object& width, const py::object& height,
                                       const py::object& samples) {
  sequence::RenderRequest request = self.request;
  if (!width.is_none()) request.width = width.cast<int>();
  if (!height.is_none()) request.height = height.cast<int>();
  if (!samples.is_none()) request.samples = samples.cast<int>();
  return request;
}

py::array_t<float> render(const PyScene& self, int frame, const py::object& width, const py::object& height,
                          const py::object& samples, int threads) {
  sequence::RenderRequest request = render_request(self, width, height, samples);
  request.frames = std::to_string(frame);
  request.threads = threads;
  request.in_memory = true;
  image::Image image;
  {
    py::gil_scoped_release unlocked;
    const sequence::PreparedRender prepared = sequence::prepare_render(request);
    image = sequence::render_frame(prepared, frame);
  }
  py::array_t<float> pixels({static_cast<py::ssize_t>(image.height), static_cast<py::ssize_t>(image.width),
                             static_cast<py::ssize_t>(image::Image::channels)});
  std::copy(image.rgba.begin(), image.rgba.end(), pixels.mutable_data());
  return pixels;
}

py::dict render_sequence(const PyScene& self, const py::object& frames, const std::string& output,
                         const py::object& width, const py::object& height, const py::object& samples, int threads,
                         bool skip_existing, const py::object& shutter, const std::string& exr_compression,
                         const py::object& aov) {
  sequence::RenderRequest request = render_request(self, width, height, samples);
  request.frames = frame_spec(frames);
  request.output = output;
  request.threads = threads;
  request.skip_existing = skip_existing;
  if (!shutter.is_none()) request.shutter = shutter.cast<double>();
  request.exr_compression = exr_compression;
  // The passes as `--aov` names them: "depth,normal" or ["depth", "normal"].
  if (py::isinstance<py::str>(aov)) {
    request.aov = aov.cast<std::string>();
  } else if (!aov.is_none()) {
    for (const std::string& pass : aov.cast<std::vector<std::string>>())
      request.aov += (request.aov.empty() ? "" : ",") + pass;
  }
  sequence::SequenceResult result;
  std::vector<std::string> files;
  {
    py::gil_scoped_release unlocked;
    sequence::PreparedRender prepared = sequence::prepare_render(request);
    sequence::SequenceHooks hooks;
    hooks.frame_rendered = [&](int, const std::string& path) { files.push_back(path); };
    result = sequence::render_sequence(prepared.scene, std::move(prepared.prototypes), prepared.job, hooks);
  }
  if (result.error) throw std::runtime_error(*result.error);
  py::dict summary;
  summary["frames"] = result.rendered;
  summary["files"] = files;
  summary["kept"] = result.kept;
  summary["rays"] = result.totals.rays;
  summary["trace_seconds"] = result.trace_seconds;
  summary["total_seconds"] = result.total_seconds;
  return summary;
}

}  // namespace

void register_scene(py::module_& module) {
  py::class_<PyScene>(module, "Scene", "A scene file or glTF asset as pace reads it (pace.load)")
      .def_property_readonly(
          "fps", [](const PyScene& self) { return self.scene.fps; }, "frames per second")
      .def_property_readonly(
          "frames", [](const PyScene& self) { return sequence::scene_frame_range(self.scene); },
          "the scene's frames, first to last")
      .def_property_readonly(
          "objects",
          [](const PyScene& self) {
            std::vector<std::string> names;
            for (const scene::SceneObject& object : self.scene.objects) names.push_back(object.name);
            return names;
          },
          "every object's name, in scene order")
      .def_property_readonly(
          "file", [](const PyScene& self) { return self.request.scene; }, "the file it was read from")
      .def("speed", &speed, py::arg("object") = py::none(), py::arg("frames") = py::none(),
           R"(How evenly objects move, as `pace speed --json` measures it (docs/speed.md).

object: a name or a list of names (default: every object on a path, every animated glTF node).
frames: a frame list ("1-48x2,60"), a list of frames, or None for the scene's range.
Returns {name: {...}}: per frame NumPy arrays frame, time (seconds), u, s (scene units from the
path's start), position (N, 3) world, speed and step (scene units per frame, to the next frame),
screen (N, 2) pixels (NaN behind the camera) and screen_step (pixels); then timing, steps,
length (scene units) and summary {mean_step, cv, max_deviation, max_deviation_frames}.)")
      .def("render", &render, py::arg("frame"), py::arg("width") = py::none(), py::arg("height") = py::none(),
           py::arg("samples") = py::none(), py::arg("threads") = 0,
           R"(One frame as a float32 array (height, width, 4), row 0 at the top: linear RGBA, the
pixels the EXR of `pace render` holds (RGB includes the background where coverage A < 1,
docs/images.md). width, height in pixels, samples per pixel (default: the scene's); threads 0: all.)")
      .def("render_sequence", &render_sequence, py::arg("frames") = py::none(), py::arg("output") = "",
           py::arg("width") = py::none(), py::arg("height") = py::none(), py::arg("samples") = py::none(),
           py::arg("threads") = 0, py::arg("skip_existing") = false, py::arg("shutter") = py::none(),
           py::arg("exr_compression") = sequence::default_exr_compression, py::arg("aov") = py::none(),
           R"(Writes frames as `pace render` does (the same pipeline, the same files).

frames: a frame list ("1-48x2,60"), a list, or None for the scene's range. output: a pattern
("out/ball.####.exr"; default out/<scene>.####.exr). shutter in frames. aov: passes beside the
beauty, as `pace render --aov` takes them ("depth,normal,motion,cryptomatte" or a list; EXR with
a lossless compression only; docs/images.md). Returns {frames, files,
kept, rays, trace_seconds, total_seconds}; a frame that cannot be rendered or written raises
RuntimeError.)");
  module.def("load", &load, py::arg("path"), py::arg("animation") = py::none(), py::arg("fps") = py::none(),
             py::arg("camera") = py::none(),
             R"(Reads a scene file (JSON, docs/scene-format.md) or a glTF asset (.gltf, .glb: animation a
name or an index, fps frames per second, camera a name; docs/gltf.md) as the command line does.
Bad input raises pace.InputError naming the file and the place.)");
}

}  // namespace pace::python
