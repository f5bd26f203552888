#include "pace/cli/render_options.h"

#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

#include "pace/cli/scene_path.h"
#include "pace/image/frame_list.h"
#include "pace/image/input_error.h"
#include "pace/scene/scene_loader.h"
#include "pace/sequence/output_files.h"
#include "pace/trace/render_limits.h"

namespace pace::cli {

using render::InputError;

void add_asset_options(CLI::App& command, render::AssetOptions& options) {
  command.add_option("--camera", options.camera,
                     "glTF assets: the camera node (or camera) to look through; default: the scene's first");
  command.add_option("--animation", options.animation,
                     "glTF assets: play this animation (a name or an index); default: all at once");
  command.add_option("--fps", options.fps, "glTF assets: frames per second; frame n shows t = n / fps (default 24)");
}

void print_warnings(const std::string& command, const render::Scene& scene) {
  for (const std::string& warning : scene.warnings) fmt::print(stderr, "pace {}: warning: {}\n", command, warning);
}

void add_render_options(CLI::App& command, RenderOptions& options, OutputOption output) {
  command.add_option("scene", options.scene,
                     "Scene file (JSON) or glTF asset (.gltf, .glb); default: the preview scene, scenes/preview.json");
  command.add_option("--frames", options.frames, "Frames to render, e.g. 1-48x2,60 (default: the scene's range)");
  if (output == OutputOption::pattern) {
    command.add_option("-o,--output", options.output,
                       "Output pattern: #### or # (4 digits), @@@ (a digit each) or %04d; format from the extension "
                       "(.exr, .png). Default: out/<scene>.####.exr");
  }
  command.add_option("--width", options.width, "Image width in pixels (overrides the scene)");
  command.add_option("--height", options.height, "Image height in pixels (overrides the scene)");
  command.add_option("--samples", options.samples, "Samples per pixel (overrides the scene)");
  command.add_option("--threads", options.threads, "Render threads (0: all cores)")->check(CLI::NonNegativeNumber);
  command.add_flag("--skip-existing", options.skip_existing, "Keep frames already written and readable");
  command.add_option("--shutter", options.shutter, "Motion blur shutter interval in frames (0: none)");
  command
      .add_option("--exr-compression", options.exr_compression, "EXR compression: " + render::exr_compression_names())
      ->capture_default_str();
  add_asset_options(command, options.asset);
}

std::vector<std::string> render_arguments(const RenderOptions& options, const std::string& frames) {
  std::vector<std::string> arguments;
  if (!options.scene.empty()) arguments.push_back(options.scene);
  const auto add = [&](const char* name, const std::string& value) {
    arguments.push_back(name);
    arguments.push_back(value);
  };
  if (!frames.empty()) add("--frames", frames);
  if (!options.output.empty()) add("--output", options.output);
  if (options.width) add("--width", std::to_string(*options.width));
  if (options.height) add("--height", std::to_string(*options.height));
  if (options.samples) add("--samples", std::to_string(*options.samples));
  if (options.threads != 0) add("--threads", std::to_string(options.threads));
  if (options.shutter) add("--shutter", fmt::format("{}", *options.shutter));
  add("--exr-compression", options.exr_compression);
  if (!options.asset.camera.empty()) add("--camera", options.asset.camera);
  if (!options.asset.animation.empty()) add("--animation", options.asset.animation);
  if (options.asset.fps) add("--fps", fmt::format("{}", *options.asset.fps));
  if (options.skip_existing) arguments.push_back("--skip-existing");
  return arguments;
}

void check_image_settings(int width, int height, int samples, double shutter) {
  using render::max_image_side;
  if (width < 1 || width > max_image_side) {
    throw InputError(fmt::format("image width {}: expected 1 to {} pixels", width, max_image_side));
  }
  if (height < 1 || height > max_image_side) {
    throw InputError(fmt::format("image height {}: expected 1 to {} pixels", height, max_image_side));
  }
  if (samples < 1 || samples > render::max_samples) {
    throw InputError(fmt::format("samples {}: expected 1 to {} per pixel", samples, render::max_samples));
  }
  if (!std::isfinite(shutter) || shutter < 0 || shutter > render::max_shutter) {
    throw InputError(fmt::format("shutter {}: expected 0 to {} frames", shutter, render::max_shutter));
  }
}

std::vector<int> scene_frame_range(const render::Scene& scene) {
  std::vector<int> frames;
  for (int f = scene.frame_start; f <= scene.frame_end; ++f) frames.push_back(f);
  return frames;
}

std::vector<int> frames_option(const std::string& spec, const render::Scene& scene) {
  if (spec.empty()) return scene_frame_range(scene);
  try {
    return render::parse_frame_list(spec);
  } catch (const InputError& e) {
    throw InputError(fmt::format("--frames \"{}\": {}", spec, e.what()));
  }
}

PreparedRender prepare_render(const RenderOptions& options) {
  const ScenePath path = resolve_scene_path(options.scene);
  PreparedRender prepared;
  prepared.scene_file = path.file;
  prepared.scene = render::load_scene(path.file, options.asset);
  render::Scene& scene = prepared.scene;
  // An asset's image has its camera's aspect ratio: one side given, the other follows.
  const double aspect = static_cast<double>(scene.image.width) / scene.image.height;
  if (scene.from_asset && options.width && !options.height) {
    scene.image.height = std::max(1, static_cast<int>(std::lround(*options.width / aspect)));
  }
  if (scene.from_asset && options.height && !options.width) {
    scene.image.width = std::max(1, static_cast<int>(std::lround(*options.height * aspect)));
  }
  if (options.width) scene.image.width = *options.width;
  if (options.height) scene.image.height = *options.height;
  if (options.samples) scene.image.samples = *options.samples;
  if (options.shutter) scene.shutter = *options.shutter;
  check_image_settings(scene.image.width, scene.image.height, scene.image.samples, scene.shutter);

  render::SequenceJob& job = prepared.job;
  job.frames = frames_option(options.frames, scene);
  job.pattern = options.output.empty() ? render::default_output_pattern(path.file) : options.output;
  job.compression = render::parse_exr_compression(options.exr_compression);
  render::check_output_pattern(job.pattern, job.frames);
  job.skip_existing = options.skip_existing;
  job.scene_label = path.label;
  job.settings.width = scene.image.width;
  job.settings.height = scene.image.height;
  job.settings.samples = scene.image.samples;
  job.settings.threads = options.threads;
  job.settings.shutter = scene.shutter;
  prepared.prototypes = render::build_prototypes(scene);
  return prepared;
}

}  // namespace pace::cli
