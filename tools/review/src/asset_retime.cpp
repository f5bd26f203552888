#include "pace/review/asset_retime.h"

#include <algorithm>
#include <system_error>
#include <variant>

#include <fmt/core.h>

#include "pace/base/input_error.h"
#include "pace/base/json_text.h"
#include "pace/export/retime_timing.h"
#include "pace/measure/retime_figures.h"
#include "pace/measure/speed_samples.h"
#include "pace/scene/scene_loader.h"
#include "timing_knots.h"

namespace pace::review {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const std::string& pointer, const std::string& what) {
  throw base::InputError(fmt::format("request body: {}: {}", pointer, what));
}

nlohmann::json measures_json(const measure::ObjectSpeed& speed) {
  return {{"length", speed.length},
          {"mean_step", speed.summary.mean_step},
          {"cv", speed.summary.cv},
          {"still", speed.summary.still}};
}

// The output: a plain file name in the asset's folder, never the asset itself.
fs::path output_path(const fs::path& asset, const nlohmann::json& output) {
  if (!output.is_string()) refuse("/output", "expected a file name (a string)");
  const std::string name = output.get<std::string>();
  const fs::path relative(name);
  if (name.empty() || relative.has_parent_path() || relative.is_absolute() || name == "." || name == ".." ||
      name.find('/') != std::string::npos || name.find('\\') != std::string::npos)
    refuse("/output", fmt::format("\"{}\": expected a file name in the asset's folder, without a directory", name));
  const fs::path path = asset.parent_path() / relative;
  std::error_code error;
  if (fs::equivalent(asset, path, error) && !error)
    refuse("/output",
           fmt::format("\"{}\" is the served asset: name another output (its original keys would be lost)", name));
  return path;
}

// Linear between the measured whole frames: the reference the node's knots are fitted to.
double sampled_fraction(const std::vector<int>& frames, const std::vector<double>& fraction, double t) {
  if (t <= frames.front()) return fraction.front();
  if (t >= frames.back()) return fraction.back();
  const auto next = static_cast<std::size_t>(std::upper_bound(frames.begin(), frames.end(), t) - frames.begin());
  const double a = frames[next - 1], b = frames[next];
  return fraction[next - 1] + (fraction[next] - fraction[next - 1]) * (t - a) / (b - a);
}

}  // namespace

EditAnswer asset_node_timing(const fs::path& asset, const scene::AssetOptions& options, const std::string& name) {
  try {
    const scene::Scene scene = scene::load_scene(asset.string(), options);
    std::vector<int> frames;
    for (int f = scene.frame_start; f <= scene.frame_end; ++f) frames.push_back(f);
    const auto named = std::find_if(scene.objects.begin(), scene.objects.end(),
                                    [&](const scene::SceneObject& o) { return o.name == name && o.animated; });
    if (named == scene.objects.end())
      return {404, {{"error", fmt::format("{}: no animated node named \"{}\"", asset.string(), name)}}, {}};
    const measure::ObjectSpeed speed =
        measure::measure_object_speed(scene, static_cast<std::size_t>(named - scene.objects.begin()), frames);
    std::vector<double> fraction;
    for (const measure::SpeedSample& sample : speed.samples)
      fraction.push_back(speed.length > 0 ? sample.s / speed.length : 0.0);
    nlohmann::json knots = nlohmann::json::array();
    const anim::FrameInterval interval{static_cast<double>(frames.front()), static_cast<double>(frames.back())};
    for (const anim::DistanceKnot& knot :
         knots_reproducing([&](double t) { return sampled_fraction(frames, fraction, t); }, interval))
      knots.push_back({knot.time, knot.distance});
    return {200,
            {{"object", name},
             {"timing", nullptr},
             {"length", speed.length},
             {"frames", frames},
             {"fraction", fraction},
             {"knots", std::move(knots)},
             {"asset", true}},
            {}};
  } catch (const std::invalid_argument& e) {
    return {400, {{"error", e.what()}}, {}};
  }
}

exporter::RetimeTiming retime_timing_from_json(const nlohmann::json& timing) {
  if (!timing.is_object()) refuse("/timing", "expected a timing object, e.g. {\"type\": \"constant-speed\"}");
  // The JSON read into the words pace retime and pace.retime give; the export library checks them.
  exporter::RetimeTimingWords words;
  if (!timing.contains("type") || !timing["type"].is_string())
    refuse("/timing/type", "expected constant-speed, ease-in-out, distance-time or parametric");
  words.type = timing["type"].get<std::string>();
  if (timing.contains("ease")) {
    if (!timing["ease"].is_string()) refuse("/timing/ease", "expected sine or constant-acceleration");
    words.ease = timing["ease"].get<std::string>();
  }
  for (const auto& [key, fraction] : {std::pair{"ease_in", &words.ease_in}, std::pair{"ease_out", &words.ease_out}}) {
    if (!timing.contains(key)) continue;
    if (!timing[key].is_number()) refuse(fmt::format("/timing/{}", key), "expected a fraction from 0 to 1");
    *fraction = timing[key].get<double>();
  }
  if (timing.contains("knots")) {
    const nlohmann::json& knots = timing["knots"];
    if (!knots.is_array() || knots.empty()) refuse("/timing/knots", "expected knots [[frame, fraction], ...]");
    words.knots.emplace();
    for (std::size_t k = 0; k < knots.size(); ++k) {
      const nlohmann::json& knot = knots[k];
      if (!knot.is_array() || knot.size() != 2 || !knot[0].is_number() || !knot[1].is_number())
        refuse(fmt::format("/timing/knots/{}", k), "expected a knot [frame, fraction]");
      words.knots->push_back({knot[0].get<double>(), knot[1].get<double>()});
    }
  }
  const exporter::RetimeTimingArguments arguments{"/timing/type", "/timing/ease", "/timing/ease_in", "/timing/ease_out",
                                                  "/timing/knots [[frame, fraction], ...]"};
  try {
    return exporter::retime_timing_from(words, arguments);
  } catch (const base::InputError& e) {
    throw base::InputError(fmt::format("request body: {}", e.what()));
  }
}

EditAnswer retime_asset(const fs::path& asset, const scene::AssetOptions& options, const std::string& body) {
  try {
    const auto parsed = base::parse_json_text(body);
    if (const auto* failure = std::get_if<base::JsonParseFailure>(&parsed)) {
      const base::TextPlace place = base::place_in_text(body, failure->offset.value_or(body.size()));
      refuse(fmt::format("{}:{}", place.line, place.column), fmt::format("invalid JSON: {}", failure->reason));
    }
    const nlohmann::json& request = std::get<nlohmann::json>(parsed);
    if (!request.is_object()) refuse("", "expected {\"node\", \"timing\", \"output\"}");
    if (!request.contains("node") || !request["node"].is_string()) refuse("/node", "expected the node's name");
    const fs::path output = output_path(asset, request.value("output", nlohmann::json()));
    const bool overwrite = request.value("overwrite", false);
    std::error_code error;
    if (fs::exists(output, error) && !overwrite) {
      return {409, {{"error", fmt::format("{} exists: send \"overwrite\": true to replace it", output.string())}}, {}};
    }
    exporter::RetimeRequest retime;
    retime.input = asset.string();
    retime.node = request["node"].get<std::string>();
    retime.animation = options.animation;
    retime.fps = options.fps.value_or(scene::default_asset_fps);
    retime.timing = retime_timing_from_json(request.value("timing", nlohmann::json()));
    if (request.contains("frames")) {
      const nlohmann::json& range = request["frames"];
      if (!range.is_array() || range.size() != 2 || !range[0].is_number_integer() || !range[1].is_number_integer())
        refuse("/frames", "expected [first, last] whole frames");
      retime.first_frame = range[0].get<int>();
      retime.last_frame = range[1].get<int>();
    }
    // Retimed, measured and (where retiming the node alone cannot change its world speed) refused as
    // pace retime does, before anything is written.
    const measure::RetimeFigures figures =
        measure::retime_with_figures(retime, exporter::gltf_container_for(output), output.string());
    const exporter::RetimeResult& result = figures.result;
    exporter::write_gltf_output(output, result.bytes);
    return {200,
            {{"ok", true},
             {"output", output.filename().string()},
             {"node", result.node_name},
             {"frames", {result.first_frame, result.last_frame}},
             {"before", measures_json(figures.before)},
             {"after", measures_json(figures.after)}},
            {}};
  } catch (const std::invalid_argument& e) {
    return {400, {{"error", e.what()}}, {}};
  }
}

}  // namespace pace::review
