#include "pace/measure/retime_figures.h"

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <fmt/core.h>

#include "pace/gltf/asset_error.h"
#include "pace/gltf/gltf_loader.h"
#include "pace/scene/asset_scene.h"

namespace pace::measure {
namespace {

// The node as `pace speed` measures it, over the retimed frames.
ObjectSpeed measure_retimed_node(const scene::Scene& scene, const exporter::RetimeResult& result) {
  std::vector<int> frames;
  for (int f = result.first_frame; f <= result.last_frame; ++f) frames.push_back(f);
  return measure_speeds(scene, frames, {result.node_name}).front();
}

}  // namespace

double world_deviation_from_timing(const ObjectSpeed& speed, const anim::DistanceTiming& timing) noexcept {
  const std::vector<SpeedSample>& samples = speed.samples;
  if (samples.size() < 2) return 0;
  double total = 0;
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) total += samples[i].step;
  if (!(total > 0)) return 0;
  double squares = 0;
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
    const double asked =
        total * (timing.progress(samples[i + 1].frame, total) - timing.progress(samples[i].frame, total));
    squares += (samples[i].step - asked) * (samples[i].step - asked);
  }
  const double steps = static_cast<double>(samples.size() - 1);
  return std::sqrt(squares / steps) / (total / steps);
}

RetimeFigures retime_with_figures(const exporter::RetimeRequest& request, exporter::GltfContainer container,
                                  const std::string& output) {
  RetimeFigures figures;
  figures.result = exporter::retime_gltf(request, container);
  const exporter::RetimeResult& result = figures.result;
  scene::AssetOptions options;
  options.animation = request.animation;
  options.fps = request.fps;
  // Before from the asset the retime read (the input is read once), after from the bytes to be written.
  figures.before = measure_retimed_node(scene::scene_from_asset(result.input, options), result);
  const std::span<const std::uint8_t> bytes(result.bytes.data(), result.bytes.size());
  figures.after = measure_retimed_node(
      scene::scene_from_asset(gltf::parse_gltf(bytes, output, {.fps = request.fps}), options), result);
  if (request.scope != exporter::RetimeScope::unspecified || !result.moving_ancestor || result.timing.is_parametric())
    return figures;
  const double before = world_deviation_from_timing(figures.before, result.timing);
  const double after = world_deviation_from_timing(figures.after, result.timing);
  if (after < before * (1 - min_world_deviation_gain)) return figures;
  const bool constant = result.timing.kind() == anim::DistanceTimingKind::constant_speed;
  throw gltf::AssetError(
      request.input, fmt::format("/nodes/{}", result.node),
      fmt::format("retiming node \"{}\" alone does not change its world speed: its world steps' {} {:.3g} before, "
                  "{:.3g} after, as its animated ancestor \"{}\" moves it; {}, or --scope node to write it anyway",
                  result.node_name, constant ? "cv" : "deviation from the timing", before, after,
                  *result.moving_ancestor, exporter::animation_scope_hint));
}

}  // namespace pace::measure
