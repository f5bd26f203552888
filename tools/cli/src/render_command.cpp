// `pace render`: a scene file to an image sequence, through the sequence pipeline
// (pace/sequence/sequence_render.h): frames render one after another, each frame's tiles in
// parallel on all cores, while a writer thread encodes and writes the previous frame.

#include <chrono>
#include <cstdio>
#include <memory>

#include <fmt/core.h>
#include <unistd.h>

#include "pace/cli/command.h"
#include "pace/cli/progress.h"
#include "pace/cli/render_options.h"
#include "pace/cli/tool_commands.h"
#include "pace/sequence/sequence_render.h"
#include "pace/sequence/shading_mode.h"

namespace pace::cli {
namespace {

struct RenderCommandOptions {
  sequence::RenderRequest render;
  std::string shading = sequence::shading_lit;
  bool stats = false;
  bool quiet = false;
};

int run_render(const RenderCommandOptions& options, const ToolCommandsLoader& tools) {
  const auto started = std::chrono::steady_clock::now();
  // Bad input throws base::InputError: run_action() reports it, exit 2, before any frame exists.
  const bool speed_shading = sequence::speed_shading_requested(options.shading);
  sequence::PreparedRender prepared = sequence::prepare_render(options.render);
  if (speed_shading) {
    const trace::RenderSettings& settings = prepared.job.settings;
    prepared.job.colors = tools().speed_colors(prepared.scene, prepared.job.frames, settings.width, settings.height);
  }
  if (!options.quiet) print_warnings("render", prepared.scene);

  std::unique_ptr<Progress> progress;
  sequence::SequenceHooks hooks;
  hooks.started = [&](int frame_count) {
    progress = std::make_unique<Progress>(frame_count, options.quiet, isatty(fileno(stderr)) != 0);
  };
  hooks.frame_rendered = [&](int frame, const std::string& path) { progress->frame_done(frame, path); };
  const sequence::SequenceResult result =
      sequence::render_sequence(prepared.scene, std::move(prepared.prototypes), prepared.job, hooks);
  if (progress) progress->finish();
  if (result.error) {
    fmt::print(stderr, "pace render: {}\n", *result.error);
    return exit_failure;
  }

  if (options.stats) {
    const double total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const trace::RenderSettings& settings = prepared.job.settings;
    const long long pixels = static_cast<long long>(result.rendered.size()) * settings.width * settings.height;
    // Keys are only ever appended: scripts read trace_s and mrays_per_s.
    fmt::print(
        "stats: frames={} pixels={} rays={} trace_s={:.3f} total_s={:.3f} mrays_per_s={:.2f} evaluate_s={:.3f} "
        "encode_s={:.3f} wait_s={:.3f}\n",
        result.rendered.size(), pixels, result.totals.rays, result.trace_seconds, total_seconds,
        result.trace_seconds > 0 ? static_cast<double>(result.totals.rays) / result.trace_seconds / 1e6 : 0.0,
        result.evaluate_seconds, result.encode_seconds, result.wait_seconds);
  }
  return exit_ok;
}

}  // namespace

void add_render_command(CLI::App& app, CommandAction& action, const ToolCommandsLoader& tools) {
  auto options = std::make_shared<RenderCommandOptions>();
  CLI::App* render = app.add_subcommand("render", "Render a scene to an image sequence (EXR or PNG)");
  add_render_options(*render, options->render);
  render
      ->add_option("--shading", options->shading,
                   fmt::format("{}: the scene's lights and materials; {}: each object pace speed measures in the "
                               "colour of its speed against its mean (blue slow, red fast, +-50%), the rest grey, a "
                               "legend in the corner (docs/images.md)",
                               sequence::shading_lit, sequence::shading_speed))
      ->capture_default_str();
  render->add_flag("--stats", options->stats, "End with a line of render statistics");
  render->add_flag("--quiet", options->quiet, "No progress output");
  render->callback([options, &action, tools] { action = [options, tools] { return run_render(*options, tools); }; });
}

}  // namespace pace::cli
