// `pace render`: a scene file to an image sequence.
//
// Frames are rendered one after another (each frame's tiles in parallel on all cores) while a
// writer thread encodes and writes the previous frame, so encoding overlaps rendering.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include <fmt/core.h>
#include <unistd.h>

#include "command.h"
#include "output_check.h"
#include "pace/renderer/frame_list.h"
#include "pace/renderer/frame_pattern.h"
#include "pace/renderer/image_output.h"
#include "pace/renderer/renderer.h"
#include "pace/renderer/scene.h"
#include "pace/renderer/scene_evaluator.h"
#include "pace/renderer/scene_loader.h"
#include "progress.h"
#include "scene_path.h"

namespace pace::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct RenderOptions {
  std::string scene;   // empty: the default preview scene
  std::string frames;  // frame list, e.g. "1-48x2,60"; empty: the scene's range
  std::string output;  // pattern; empty: out/<scene name>.####.exr
  std::optional<int> width, height, samples;
  int threads = 0;  // 0: all cores
  bool skip_existing = false;
  std::optional<double> shutter;  // in frames
  std::string exr_compression = "zip";
  bool stats = false;
  bool quiet = false;
};

// One finished frame waiting for the writer thread.
struct PendingFrame {
  int frame;
  std::string path;
  render::Image image;
};

// Encodes and writes frames on its own thread; at most `capacity` frames wait, so memory stays flat.
class FrameWriter {
 public:
  FrameWriter(render::OutputMetadata metadata, render::ExrCompression compression)
      : metadata_(std::move(metadata)), compression_(compression), thread_([this] { run(); }) {}
  ~FrameWriter() { finish(); }

  void push(PendingFrame frame) {
    std::unique_lock lock(mutex_);
    space_.wait(lock, [&] { return queue_.size() < capacity || failed_; });
    queue_.push_back(std::move(frame));
    ready_.notify_one();
  }
  // Waits for every queued frame; returns the first write error, if any.
  std::optional<std::string> finish() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
      ready_.notify_one();
    }
    if (thread_.joinable()) thread_.join();
    return error_;
  }
  bool failed() const { return failed_; }
  int written() const { return written_; }

 private:
  static constexpr std::size_t capacity = 2;

  void run() {
    for (;;) {
      PendingFrame frame;
      {
        std::unique_lock lock(mutex_);
        ready_.wait(lock, [&] { return !queue_.empty() || done_; });
        if (queue_.empty()) return;
        frame = std::move(queue_.front());
        queue_.pop_front();
        space_.notify_one();
      }
      if (failed_) continue;
      try {
        render::OutputMetadata metadata = metadata_;
        metadata.frame = frame.frame;
        render::write_image(frame.image, frame.path, metadata, compression_);
        ++written_;
      } catch (const std::exception& e) {
        std::lock_guard lock(mutex_);
        error_ = e.what();
        failed_ = true;
        space_.notify_all();
      }
    }
  }

  render::OutputMetadata metadata_;
  render::ExrCompression compression_;
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<PendingFrame> queue_;
  bool done_ = false;
  std::atomic<bool> failed_{false};
  std::atomic<int> written_{0};
  std::optional<std::string> error_;
  std::thread thread_;
};

std::vector<int> parse_frames_option(const std::string& spec) {
  try {
    return render::parse_frame_list(spec);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("--frames \"{}\": {}", spec, e.what()));
  }
}

int run_render(const RenderOptions& options) {
  const auto started = Clock::now();
  const std::string scene_file = resolve_scene_path(options.scene);

  // Everything that can be wrong with the input is found here, before any frame is written.
  render::Scene scene;
  std::vector<int> frames;
  std::string pattern;
  render::ExrCompression compression{};
  render::ScenePrototypes prototypes;
  try {
    scene = render::load_scene(scene_file);
    if (options.width) scene.image.width = *options.width;
    if (options.height) scene.image.height = *options.height;
    if (options.samples) scene.image.samples = *options.samples;
    if (options.shutter) scene.shutter = *options.shutter;
    check_image_settings(scene.image.width, scene.image.height, scene.image.samples, scene.shutter);
    frames = options.frames.empty() ? scene_frame_range(scene) : parse_frames_option(options.frames);
    pattern = options.output.empty() ? default_output_pattern(scene_file) : options.output;
    compression = parse_exr_compression(options.exr_compression);
    check_output_pattern(pattern, frames);
    prototypes = render::build_prototypes(scene);
  } catch (const std::invalid_argument& e) {  // render::SceneError included
    fmt::print(stderr, "pace render: {}\n", e.what());
    return exit_bad_input;
  }

  // A killed render may have left temporary files; frames already on disk and readable are kept
  // with --skip-existing, truncated ones are redone.
  remove_stale_temporaries(pattern, frames.front());
  std::vector<int> todo;
  for (int frame : frames) {
    const std::string path = render::expand_frame_pattern(pattern, frame);
    if (options.skip_existing && is_complete_image(path)) continue;
    todo.push_back(frame);
  }

  render::RenderSettings settings;
  settings.width = scene.image.width;
  settings.height = scene.image.height;
  settings.samples = scene.image.samples;
  settings.threads = options.threads;
  settings.shutter = scene.shutter;

  Progress progress(static_cast<int>(todo.size()), options.quiet, isatty(fileno(stderr)) != 0);
  render::FrameStats total;
  double trace_seconds = 0;
  try {
    render::Renderer renderer(std::move(prototypes.prototypes), settings);
    FrameWriter writer(render::OutputMetadata{scene.fps, 0, scene_file}, compression);
    for (int frame : todo) {
      if (writer.failed()) break;
      const auto frame_started = Clock::now();
      const render::FrameDescription description =
          render::describe_frame(scene, prototypes, static_cast<double>(frame), scene.shutter);
      render::FrameStats stats;
      render::Image image = renderer.render(description, &stats);
      trace_seconds += std::chrono::duration<double>(Clock::now() - frame_started).count();
      total.rays += stats.rays;
      const std::string path = render::expand_frame_pattern(pattern, frame);
      writer.push(PendingFrame{frame, path, std::move(image)});
      progress.frame_done(frame, path);
    }
    if (const auto error = writer.finish()) {
      progress.finish();
      fmt::print(stderr, "pace render: {}\n", *error);
      return exit_failure;
    }
  } catch (const std::exception& e) {
    progress.finish();
    fmt::print(stderr, "pace render: {}\n", e.what());
    return exit_failure;
  }
  progress.finish();

  if (options.stats) {
    const double total_seconds = std::chrono::duration<double>(Clock::now() - started).count();
    const long long pixels = static_cast<long long>(todo.size()) * settings.width * settings.height;
    fmt::print("stats: frames={} pixels={} rays={} trace_s={:.3f} total_s={:.3f} mrays_per_s={:.2f}\n", todo.size(),
               pixels, total.rays, trace_seconds, total_seconds,
               trace_seconds > 0 ? static_cast<double>(total.rays) / trace_seconds / 1e6 : 0.0);
  }
  return exit_ok;
}

}  // namespace

void add_render_command(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* render = app.add_subcommand("render", "Render a scene to an image sequence (EXR or PNG)");
  render->add_option("scene", options->scene, "Scene file (JSON); default: the preview scene in scenes/");
  render->add_option("--frames", options->frames, "Frames to render, e.g. 1-48x2,60 (default: the scene's range)");
  render->add_option("-o,--output", options->output,
                     "Output pattern: #### or # (4 digits), @@@ (a digit each) or %04d; format from the extension "
                     "(.exr, .png). Default: out/<scene>.####.exr");
  render->add_option("--width", options->width, "Image width in pixels (overrides the scene)");
  render->add_option("--height", options->height, "Image height in pixels (overrides the scene)");
  render->add_option("--samples", options->samples, "Samples per pixel (overrides the scene)");
  render->add_option("--threads", options->threads, "Render threads (0: all cores)")->check(CLI::NonNegativeNumber);
  render->add_flag("--skip-existing", options->skip_existing, "Keep frames already written and readable");
  render->add_option("--shutter", options->shutter, "Motion blur shutter interval in frames (0: none)");
  render->add_option("--exr-compression", options->exr_compression, "EXR compression: zip, piz, rle, none")
      ->capture_default_str();
  render->add_flag("--stats", options->stats, "End with a line of render statistics");
  render->add_flag("--quiet", options->quiet, "No progress output");
  render->callback([options, &action] { action = [options] { return run_render(*options); }; });
}

}  // namespace pace::cli
