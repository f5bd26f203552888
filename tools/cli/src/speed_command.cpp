// `pace speed`: how evenly path objects travel — numbers per frame (table, JSON or CSV), a
// uniformity check for scripts and CI, a speed graph and a stroboscopic image. With --from-frames,
// the same numbers measured from a rendered sequence's Cryptomatte mattes (frame_matte_speed.h).

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "pace/base/input_error.h"
#include "pace/cli/command.h"
#include "pace/cli/render_options.h"
#include "pace/image/frame_list.h"
#include "pace/measure/frame_matte_speed.h"
#include "pace/measure/speed_report.h"
#include "pace/measure/speed_samples.h"
#include "pace/pictures/picture_limits.h"
#include "pace/pictures/plot_speed.h"
#include "pace/pictures/strobe_image.h"
#include "pace/scene/scene_error.h"
#include "pace/scene/scene_loader.h"
#include "pace/sequence/scene_path.h"

namespace pace::cli {
namespace {

struct SpeedOptions {
  std::string scene;
  std::string from_frames;  // a frame pattern: measure its EXRs' Cryptomatte instead of a scene
  std::vector<std::string> objects;
  std::string frames;  // empty: the scene's range
  bool json = false;
  bool csv = false;
  std::optional<double> check_uniform;  // tolerance on the coefficient of variation
  std::string plot;
  std::string compare_timing;
  int plot_width = 900;
  int plot_height = 500;
  std::string strobe;
  int strobe_every = 4;
  scene::AssetOptions asset;  // glTF assets: --camera, --animation, --fps
};

struct Measured {
  std::string source;                 // the scene file, or the frame pattern
  std::optional<scene::Scene> scene;  // none from frames
  std::vector<measure::ObjectSpeed> objects;
  std::vector<measure::ObjectSpeed> compared;  // the same objects under --compare-timing
};

// Everything that depends only on the input; throws base::InputError (SceneError included) for bad input.
Measured measure_scene(const SpeedOptions& options) {
  Measured result;
  result.source = sequence::resolve_scene_path(options.scene).file;
  const scene::Scene& scene = result.scene.emplace(scene::load_scene(result.source, options.asset));
  const std::vector<int> frames = sequence::requested_frames(options.frames, scene);
  if (options.strobe_every < 1)
    throw base::InputError(fmt::format("--strobe-every {}: expected 1 or more", options.strobe_every));
  if (!options.compare_timing.empty() && options.plot.empty())
    throw base::InputError("--compare-timing draws on the speed graph: give --plot FILE.png too");
  std::optional<anim::DistanceTiming> other_timing;
  if (!options.compare_timing.empty()) other_timing = measure::timing_for_mode(options.compare_timing, scene);
  result.objects = measure::measure_speeds(scene, frames, options.objects);
  if (other_timing) {
    for (const measure::ObjectSpeed& object : result.objects)
      result.compared.push_back(measure::measure_object_speed(scene, object.object, frames, other_timing));
  }
  print_warnings("speed", scene);
  return result;
}

Measured measure_frames(const SpeedOptions& options) {
  if (!options.scene.empty())
    throw base::InputError(fmt::format("--from-frames measures frames: give no scene ({})", options.scene));
  if (!options.strobe.empty() || !options.compare_timing.empty() || !options.asset.camera.empty() ||
      !options.asset.animation.empty()) {
    throw base::InputError("--from-frames: --strobe, --compare-timing, --camera and --animation need a scene");
  }
  measure::FramesSpeed measured =
      measure::measure_frames_speed(options.from_frames, options.frames, options.objects, options.asset.fps);
  if (!measured.fps_recorded) {
    fmt::print(stderr, "pace speed: {} records no FramesPerSecond: times at {} fps (give --fps)\n", options.from_frames,
               measured.fps);
  }
  return {options.from_frames, std::nullopt, std::move(measured.objects), {}};
}

int run_speed(const SpeedOptions& options) {
  // Bad input throws before anything is printed; run_action() reports it (exit 2). A picture
  // that cannot be drawn or written throws later, after the numbers: exit 1.
  const Measured measured = options.from_frames.empty() ? measure_scene(options) : measure_frames(options);

  if (options.json) {
    fmt::print("{}\n", measure::speed_json(measured.source, measured.objects).dump(2));
  } else if (options.csv) {
    fmt::print("{}", measure::speed_csv(measured.objects));
  } else {
    fmt::print("{}", measure::speed_table(measured.source, measured.objects));
  }
  std::fflush(stdout);

  if (!options.plot.empty()) {
    const std::vector<pictures::PlotSeries> series = pictures::speed_series(measured.objects, measured.compared);
    const pictures::PlotLayout layout = pictures::plot_layout(series, options.plot_width, options.plot_height);
    // The file name, not the path: a long directory would run off the graph.
    const bool pixels = !measured.scene;
    const std::string title = fmt::format("{}: {}", pixels ? "speed on screen" : "speed along the path",
                                          std::filesystem::path(measured.source).filename().string());
    pictures::draw_speed_plot(series, layout, title, pixels ? "pixels" : "scene units").write(options.plot);
  }
  if (!options.strobe.empty())
    pictures::render_strobe(*measured.scene, measured.objects, options.strobe_every).write(options.strobe);

  int code = exit_ok;
  if (options.check_uniform) {
    for (const measure::ObjectSpeed& object : measured.objects) {
      if (!object.summary.still && object.summary.cv > *options.check_uniform) {
        fmt::print(stderr,
                   "pace speed: {}: not uniform: coefficient of variation {:.3g} exceeds {:.3g} (largest deviation "
                   "{:.1f}% from frame {} to {})\n",
                   object.name, object.summary.cv, *options.check_uniform, 100 * object.summary.max_deviation,
                   object.summary.max_deviation_from, object.summary.max_deviation_to);
        code = exit_failure;
      }
    }
  }
  return code;
}

}  // namespace

void add_speed_command(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<SpeedOptions>();
  CLI::App* speed = app.add_subcommand(
      "speed",
      "Measure how evenly path objects travel: per-frame arc length, speed and screen position (or, with "
      "--from-frames, objects' screen positions in rendered EXR frames)");
  speed->add_option("scene", options->scene,
                    "Scene file (JSON) or glTF asset (.gltf, .glb); default: the preview scene in scenes/");
  add_asset_options(*speed, options->asset);
  speed
      ->add_option("--from-frames", options->from_frames,
                   "Measure rendered EXR frames instead (PATTERN, e.g. out/shot.####.exr): each --object's "
                   "Cryptomatte matte (pace's CryptoObject or Blender's <ViewLayer>.CryptoObject), its "
                   "coverage-weighted centre per frame, screen steps in pixels; --fps sets the times when the "
                   "frames record none")
      ->type_name("PATTERN");
  speed->add_option("--object", options->objects,
                    "Only this path object (repeat for more); default: every one. With --from-frames: a name of "
                    "the Cryptomatte manifest (required)");
  speed->add_option("--frames", options->frames,
                    "Frames to measure, e.g. 1-48x2,60 (default: the scene's range, or every frame on disk)");
  auto* json = speed->add_flag("--json", options->json, "Print JSON instead of a table");
  auto* csv = speed->add_flag("--csv", options->csv, "Print CSV instead of a table");
  json->excludes(csv);
  speed
      ->add_option("--check-uniform", options->check_uniform,
                   "Exit 1 if any checked object's coefficient of variation of steps exceeds TOL")
      ->check(CLI::NonNegativeNumber);
  speed->add_option("--plot", options->plot, "Write a speed graph (speed against frame) to this PNG");
  speed->add_option("--compare-timing", options->compare_timing,
                    "Also graph the same paths under this timing, dashed: " + measure::comparable_timing_names());
  speed->add_option("--plot-width", options->plot_width, "Speed graph width in pixels")
      ->check(CLI::Range(pictures::min_plot_width, pictures::max_plot_side))
      ->capture_default_str();
  speed->add_option("--plot-height", options->plot_height, "Speed graph height in pixels")
      ->check(CLI::Range(pictures::min_plot_height, pictures::max_plot_side))
      ->capture_default_str();
  speed->add_option("--strobe", options->strobe,
                    "Write a stroboscopic image (objects at every N-th frame, path ticked every frame) to this PNG");
  speed->add_option("--strobe-every", options->strobe_every, "Exposure every N-th measured frame")
      ->capture_default_str();
  speed->callback([options, &action] { action = [options] { return run_speed(*options); }; });
}

}  // namespace pace::cli
