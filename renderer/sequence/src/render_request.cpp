#include "pace/sequence/render_request.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

#include "pace/base/input_error.h"
#include "pace/image/aov.h"
#include "pace/image/frame_list.h"
#include "pace/image/image_output.h"
#include "pace/scene/scene_loader.h"
#include "pace/sequence/output_files.h"
#include "pace/sequence/scene_path.h"
#include "pace/world/render_limits.h"

namespace pace::sequence {

std::vector<std::string> render_arguments(const RenderRequest& request, const std::string& frames) {
  std::vector<std::string> arguments;
  if (!request.scene.empty()) arguments.push_back(request.scene);
  const auto add = [&](const char* name, const std::string& value) {
    arguments.push_back(name);
    arguments.push_back(value);
  };
  if (!frames.empty()) add("--frames", frames);
  if (!request.output.empty()) add("--output", request.output);
  if (request.width) add("--width", std::to_string(*request.width));
  if (request.height) add("--height", std::to_string(*request.height));
  if (request.samples) add("--samples", std::to_string(*request.samples));
  if (request.threads != 0) add("--threads", std::to_string(request.threads));
  if (request.shutter) add("--shutter", fmt::format("{}", *request.shutter));
  add("--exr-compression", request.exr_compression);
  if (!request.aov.empty()) add("--aov", request.aov);
  if (!request.asset.camera.empty()) add("--camera", request.asset.camera);
  if (!request.asset.animation.empty()) add("--animation", request.asset.animation);
  if (request.asset.fps) add("--fps", fmt::format("{}", *request.asset.fps));
  if (request.skip_existing) arguments.push_back("--skip-existing");
  return arguments;
}

void check_image_settings(int width, int height, int samples, double shutter) {
  if (width < 1 || width > world::max_image_side) {
    throw base::InputError(fmt::format("image width {}: expected 1 to {} pixels", width, world::max_image_side));
  }
  if (height < 1 || height > world::max_image_side) {
    throw base::InputError(fmt::format("image height {}: expected 1 to {} pixels", height, world::max_image_side));
  }
  if (samples < 1 || samples > world::max_samples) {
    throw base::InputError(fmt::format("samples {}: expected 1 to {} per pixel", samples, world::max_samples));
  }
  if (!std::isfinite(shutter) || shutter < 0 || shutter > world::max_shutter) {
    throw base::InputError(fmt::format("shutter {}: expected 0 to {} frames", shutter, world::max_shutter));
  }
}

std::vector<int> scene_frame_range(const scene::Scene& scene) {
  std::vector<int> frames;
  for (int f = scene.frame_start; f <= scene.frame_end; ++f) frames.push_back(f);
  return frames;
}

std::vector<int> requested_frames(const std::string& spec, const scene::Scene& scene) {
  if (spec.empty()) return scene_frame_range(scene);
  try {
    return image::parse_frame_list(spec);
  } catch (const base::InputError& e) {
    throw base::InputError(fmt::format("--frames \"{}\": {}", spec, e.what()));
  }
}

namespace {

// Passes need EXR files whose compression keeps every bit: pxr24 rounds floats to 24 bits, b44 and
// dwaa quantise them, which would corrupt depths and IDs.
image::AovSelection checked_aovs(const std::string& list, const std::string& pattern, const std::string& compression) {
  const image::AovSelection selection = image::parse_aov_list(list);
  if (!image::has_extension(pattern, ".exr")) {
    throw base::InputError(fmt::format("--aov \"{}\": passes need EXR output, not \"{}\"", list, pattern));
  }
  const image::ExrCompression parsed = parse_exr_compression(compression);
  if (parsed == image::ExrCompression::pxr24 || parsed == image::ExrCompression::b44 ||
      parsed == image::ExrCompression::dwaa) {
    throw base::InputError(fmt::format(
        "--aov \"{}\": --exr-compression {} is lossy and would alter the passes (use none, zip, zips, piz or rle)",
        list, compression));
  }
  return selection;
}

}  // namespace

PreparedRender prepare_render(const RenderRequest& request) {
  const ScenePath path = resolve_scene_path(request.scene);
  PreparedRender prepared;
  prepared.scene_file = path.file;
  prepared.scene = scene::load_scene(path.file, request.asset);
  scene::Scene& scene = prepared.scene;
  // An asset's image has its camera's aspect ratio: one side given, the other follows.
  const double aspect = static_cast<double>(scene.image.width) / scene.image.height;
  if (scene.from_asset && request.width && !request.height) {
    scene.image.height = std::max(1, static_cast<int>(std::lround(*request.width / aspect)));
  }
  if (scene.from_asset && request.height && !request.width) {
    scene.image.width = std::max(1, static_cast<int>(std::lround(*request.height * aspect)));
  }
  if (request.width) scene.image.width = *request.width;
  if (request.height) scene.image.height = *request.height;
  if (request.samples) scene.image.samples = *request.samples;
  if (request.shutter) scene.shutter = *request.shutter;
  check_image_settings(scene.image.width, scene.image.height, scene.image.samples, scene.shutter);
  if (request.threads < 0 || request.threads > world::max_threads) {
    throw base::InputError(
        fmt::format("--threads {}: expected 0 (all cores) to {}", request.threads, world::max_threads));
  }

  SequenceJob& job = prepared.job;
  job.frames = requested_frames(request.frames, scene);
  if (!request.in_memory) {
    job.pattern = request.output.empty() ? default_output_pattern(path.file) : request.output;
    job.compression = parse_exr_compression(request.exr_compression);
    check_output_pattern(job.pattern, job.frames);
    if (!request.aov.empty()) job.aovs = checked_aovs(request.aov, job.pattern, request.exr_compression);
  }
  job.skip_existing = request.skip_existing;
  job.scene_label = path.label;
  job.settings.width = scene.image.width;
  job.settings.height = scene.image.height;
  job.settings.samples = scene.image.samples;
  job.settings.threads = request.threads;
  job.settings.shutter = scene.shutter;
  prepared.prototypes = scene::build_prototypes(scene);
  return prepared;
}

}  // namespace pace::sequence
