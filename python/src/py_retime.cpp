// pace.retime: a glTF node's motion retimed by distance through the export library's retime
// (docs/gltf-export.md, "pace retime"), with the before/after figures `pace retime` prints, both
// measured by pace_measure as `pace speed` measures the node.

#include <filesystem>

#include <fmt/core.h>

#include "pace/anim/distance_timing.h"
#include "pace/export/gltf_retime.h"
#include "pace/export/retime_timing.h"
#include "pace/measure/retime_figures.h"
#include "pace/measure/speed_samples.h"
#include "pace/scene/asset_scene.h"
#include "py_pace.h"

namespace pace::python {
namespace {

// The keywords beyond the timing word.
const std::vector<std::string> timing_keywords{"ease",   "ease_in", "ease_out",  "knots",
                                               "frames", "fps",     "animation", "scope"};

py::dict figures(const measure::ObjectSpeed& speed) {
  py::dict result;
  result["length"] = speed.length;
  result["mean_step"] = speed.summary.mean_step;
  result["cv"] = speed.summary.cv;
  result["max_deviation"] = speed.summary.max_deviation;
  result["max_deviation_frames"] = py::make_tuple(speed.summary.max_deviation_from, speed.summary.max_deviation_to);
  return result;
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
    request.timing = retime_timing_from_keywords(timing, keys);
    if (keys.contains("scope") && !keys["scope"].is_none())
      request.scope = exporter::retime_scope_from(keys["scope"].cast<std::string>(), "scope");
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
    // Retimed, measured and (unspecified scope) refused as `pace retime` does, before anything is written.
    const measure::RetimeFigures measured = measure::retime_with_figures(request, container, output);
    const exporter::RetimeResult& result = measured.result;
    exporter::write_gltf_output(output, result.bytes);
    py::gil_scoped_acquire locked;
    summary["output"] = output;
    summary["node"] = result.node_name;
    summary["frames"] = py::make_tuple(result.first_frame, result.last_frame);
    summary["channels"] = result.channels;
    summary["keys"] = result.keys;
    summary["bytes"] = result.bytes.size();
    summary["notes"] = result.notes;
    summary["before"] = figures(measured.before);
    summary["after"] = figures(measured.after);
  }
  return summary;
}

}  // namespace

// The keywords as the export library checks them for `pace retime` and the module alike, named
// as Python spells them.
exporter::RetimeTiming retime_timing_from_keywords(const std::string& word, const py::dict& keys) {
  exporter::RetimeTimingWords words{word, std::nullopt, std::nullopt, std::nullopt, std::nullopt};
  if (keys.contains("ease")) words.ease = keys["ease"].cast<std::string>();
  if (keys.contains("ease_in")) words.ease_in = keys["ease_in"].cast<double>();
  if (keys.contains("ease_out")) words.ease_out = keys["ease_out"].cast<double>();
  if (keys.contains("knots")) {
    const DoubleArray array = DoubleArray::ensure(keys["knots"]);
    if (!array || array.ndim() != 2 || array.shape(1) != 2)
      throw base::InputError("knots: expected [(frame, fraction of the length), ...]");
    words.knots.emplace();
    for (py::ssize_t i = 0; i < array.shape(0); ++i) words.knots->push_back({array.at(i, 0), array.at(i, 1)});
  }
  const exporter::RetimeTimingArguments arguments{"timing", "ease", "ease_in", "ease_out",
                                                  "knots=[(frame, fraction), ...], e.g. [(0, 0), (48, 1)]"};
  return exporter::retime_timing_from(words, arguments);
}

void register_retime(py::module_& module) {
  module.def("retime", &retime, py::arg("asset"), py::arg("node"), py::arg("output"),
             py::arg("timing") = std::string(anim::timing_type_names[0]), py::arg("with_children") = false,
             R"(Retimes a glTF node's motion by distance, as `pace retime` does (docs/gltf-export.md).

asset: a .gltf or .glb file; node: the node's name (or name#index); output: a .glb or .gltf file
(never the asset itself). timing: "constant-speed", "ease-in-out" (ease="sine" or
"constant-acceleration" with ease_in / ease_out fractions of the frames, 0.25 each by default),
"distance-time" (knots=[(frame, fraction of the length), ...], first at the first frame, last at
the last) or "parametric". with_children: the node's descendants follow the same warp. Further
keywords: frames=(A, B) (default: the node's animated range), fps (default 24), animation (a
name or an index; default all, played together), scope ("node" or "animation"; default: node,
refused where retiming the node alone cannot change its world speed, as `pace retime` refuses).
Returns {output, node, frames, channels, keys, bytes, notes, before, after}; before and after
hold {length (asset units), mean_step (per frame), cv, max_deviation, max_deviation_frames}.)");
}

}  // namespace pace::python
