// pace.retime: a glTF node's motion retimed by distance through the export library's retime
// (docs/gltf-export.md, "pace retime"), with the before/after figures `pace retime` prints, both
// measured by pace_measure as `pace speed` measures the node.

#include <filesystem>

#include <fmt/core.h>

#include "pace/anim/distance_timing.h"
#include "pace/export/gltf_retime.h"
#include "pace/measure/speed_samples.h"
#include "pace/scene/asset_scene.h"
#include "pace/scene/scene_loader.h"
#include "py_pace.h"

namespace pace::python {
namespace {

using Kind = anim::DistanceTimingKind;

// The keywords beyond the timing word.
const std::vector<std::string> timing_keywords{"ease", "ease_in", "ease_out", "knots", "frames", "fps", "animation"};

exporter::RetimeTiming timing_from(const std::string& word, const py::dict& keys) {
  exporter::RetimeTiming timing;
  const std::size_t type = choice_index("timing", word, timing_type_names);
  if (type == 2) {
    if (!keys.contains("knots"))
      throw base::InputError("timing distance-time: expected knots=[(frame, fraction), ...], e.g. [(0, 0), (48, 1)]");
    timing.kind = Kind::distance_curve;
    const DoubleArray array = DoubleArray::ensure(keys["knots"]);
    if (!array || array.ndim() != 2 || array.shape(1) != 2)
      throw base::InputError("knots: expected [(frame, fraction of the length), ...]");
    for (py::ssize_t i = 0; i < array.shape(0); ++i) timing.knots.push_back({array.at(i, 0), array.at(i, 1)});
  } else if (keys.contains("knots")) {
    throw base::InputError(fmt::format("knots: only timing distance-time takes knots, not {}", word));
  } else if (type == 3) {
    timing.kind = Kind::parametric;
  } else if (type == 1) {
    const std::string ease = keys.contains("ease") ? keys["ease"].cast<std::string>() : std::string(ease_names[0]);
    timing.kind = choice_index("ease", ease, ease_names) == 1 ? Kind::acceleration_ease : Kind::sine_ease;
  }
  if (keys.contains("ease") && type != 1) throw base::InputError("ease: only for timing ease-in-out");
  if ((keys.contains("ease_in") || keys.contains("ease_out")) && timing.kind != Kind::acceleration_ease)
    throw base::InputError("ease_in/ease_out: only for timing ease-in-out, ease constant-acceleration");
  if (keys.contains("ease_in")) timing.ease_in = keys["ease_in"].cast<double>();
  if (keys.contains("ease_out")) timing.ease_out = keys["ease_out"].cast<double>();
  for (const auto& [name, value] : {std::pair{"ease_in", timing.ease_in}, std::pair{"ease_out", timing.ease_out}}) {
    if (!(value >= 0 && value <= 1))
      throw base::InputError(fmt::format("{} {}: expected a fraction from 0 to 1", name, value));
  }
  if (timing.ease_in + timing.ease_out > 1) {
    throw base::InputError(
        fmt::format("ease_in/ease_out: expected ease-in + ease-out ≤ 1 (fractions of the frames), "
                    "got {} + {}",
                    timing.ease_in, timing.ease_out));
  }
  return timing;
}

py::dict figures(const measure::ObjectSpeed& speed) {
  py::dict result;
  result["length"] = speed.length;
  result["mean_step"] = speed.summary.mean_step;
  result["cv"] = speed.summary.cv;
  result["max_deviation"] = speed.summary.max_deviation;
  result["max_deviation_frames"] = py::make_tuple(speed.summary.max_deviation_from, speed.summary.max_deviation_to);
  return result;
}

measure::ObjectSpeed measure_node(const scene::Scene& scene, const exporter::RetimeResult& result) {
  std::vector<int> frames;
  for (int f = result.first_frame; f <= result.last_frame; ++f) frames.push_back(f);
  return measure::measure_speeds(scene, frames, {result.node_name}).front();
}

py::dict retime(const std::string& asset, const std::string& node, const std::string& output, const std::string& timing,
                bool with_children, const py::kwargs& keys) {
  for (const auto& [key, value] : keys) {
    const std::string name = py::str(key);
    if (std::find(timing_keywords.begin(), timing_keywords.end(), name) == timing_keywords.end())
      unknown_choice("retime: keyword", name, timing_keywords);
  }
  exporter::RetimeRequest request;
  request.input = asset;
  request.node = node;
  request.with_children = with_children;
  try {
    request.timing = timing_from(timing, keys);
    if (keys.contains("frames")) {
      const auto frames = keys["frames"].cast<std::pair<int, int>>();
      if (!(frames.second > frames.first))
        throw base::InputError(
            fmt::format("frames ({}, {}): expected whole frames (A, B) with B after A", frames.first, frames.second));
      request.first_frame = frames.first;
      request.last_frame = frames.second;
    }
  } catch (const base::InputError& e) {
    throw base::InputError(fmt::format("{}: {}", asset, e.what()));  // the arguments for this file
  }
  scene::AssetOptions options;
  if (keys.contains("animation")) request.animation = options.animation = py::str(keys["animation"]);
  if (keys.contains("fps")) options.fps = keys["fps"].cast<double>();
  request.fps = options.fps.value_or(scene::default_asset_fps);
  std::error_code error;
  if (std::filesystem::equivalent(asset, output, error) && !error) {
    throw base::InputError(
        fmt::format("{}: output {} is this file; pace.retime does not write over its input (its "
                    "original keys would be lost): name another output",
                    asset, output));
  }
  py::dict summary;
  {
    py::gil_scoped_release unlocked;
    const exporter::GltfContainer container = exporter::gltf_container_for(output);
    const exporter::RetimeResult result = exporter::retime_gltf(request, container);
    const measure::ObjectSpeed before = measure_node(scene::scene_from_asset(result.input, options), result);
    exporter::write_gltf_output(output, result.bytes);
    const measure::ObjectSpeed after = measure_node(scene::load_scene(output, options), result);
    py::gil_scoped_acquire locked;
    summary["output"] = output;
    summary["node"] = result.node_name;
    summary["frames"] = py::make_tuple(result.first_frame, result.last_frame);
    summary["channels"] = result.channels;
    summary["keys"] = result.keys;
    summary["bytes"] = result.bytes.size();
    summary["notes"] = result.notes;
    summary["before"] = figures(before);
    summary["after"] = figures(after);
  }
  return summary;
}

}  // namespace

void register_retime(py::module_& module) {
  module.def("retime", &retime, py::arg("asset"), py::arg("node"), py::arg("output"),
             py::arg("timing") = std::string(anim::distance_timing_kind_names[0]), py::arg("with_children") = false,
             R"(Retimes a glTF node's motion by distance, as `pace retime` does (docs/gltf-export.md).

asset: a .gltf or .glb file; node: the node's name (or name#index); output: a .glb or .gltf file
(never the asset itself). timing: "constant-speed", "ease-in-out" (ease="sine" or
"constant-acceleration" with ease_in / ease_out fractions of the frames, 0.25 each by default),
"distance-time" (knots=[(frame, fraction of the length), ...], first at the first frame, last at
the last) or "parametric". with_children: the node's descendants follow the same warp. Further
keywords: frames=(A, B) (default: the node's animated range), fps (default 24), animation (a
name or an index; default all, played together).
Returns {output, node, frames, channels, keys, bytes, notes, before, after}; before and after
hold {length (asset units), mean_step (per frame), cv, max_deviation, max_deviation_frames}.)");
}

}  // namespace pace::python
