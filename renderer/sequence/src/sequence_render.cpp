#include "pace/sequence/sequence_render.h"

#include <chrono>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include <tbb/task_arena.h>

#include "pace/base/atomic_file.h"
#include "pace/image/frame_pattern.h"
#include "pace/image/image_overlay.h"
#include "pace/sequence/frame_source.h"
#include "pace/sequence/frame_writer.h"
#include "pace/sequence/output_files.h"
#include "pace/trace/material_mattes.h"

namespace pace::sequence {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

SequenceResult render_sequence(const scene::Scene& scene, scene::ScenePrototypes prototypes, const SequenceJob& job,
                               const SequenceHooks& hooks) {
  const auto started = Clock::now();
  SequenceResult result;
  if (job.frames.empty()) return result;

  // A killed render may have left temporary files; with skip_existing, frames already on disk and
  // readable are kept and truncated ones are redone.
  base::remove_stale_temporaries(
      std::filesystem::path(image::expand_frame_pattern(job.pattern, job.frames.front())).parent_path());
  const bool material_layer = !trace::material_matte_names(prototypes.prototypes).empty();
  std::vector<int> todo = job.skip_existing ? frames_missing_on_disk(job.pattern, job.frames,
                                                                     image::aov_channel_names(job.aovs, material_layer))
                                            : job.frames;
  result.kept = static_cast<int>(job.frames.size() - todo.size());
  if (hooks.started) hooks.started(static_cast<int>(todo.size()));

  try {
    FrameSource frames(scene, prototypes, job.settings.shutter, job.aovs);  // before the prototypes move
    trace::Renderer renderer(std::move(prototypes.prototypes), job.settings, job.aovs);
    // The scene is evaluated in parallel (world_transforms), on no more threads than it is traced.
    tbb::task_arena evaluation_arena(job.settings.threads == 0 ? tbb::task_arena::automatic : job.settings.threads);
    FrameWriter writer(image::OutputMetadata{scene.fps, 0, job.scene_label}, job.compression, hooks.frame_written);
    for (const int frame : todo) {
      if (writer.failed()) break;
      if (hooks.cancel_requested && hooks.cancel_requested()) {
        result.cancelled = true;
        break;
      }
      const auto frame_started = Clock::now();
      evaluation_arena.execute([&] { frames.advance(frame); });
      if (!job.colors.empty()) {
        const auto colors = job.colors.by_frame.find(frame);
        if (colors == job.colors.by_frame.end()) throw std::invalid_argument("no object colours for this frame");
        frames.set_flat_colors(colors->second);
      }
      result.evaluate_seconds += seconds_since(frame_started);
      trace::FrameStats stats;
      image::Image image = renderer.render(frames.frame(), &stats, frames.passes(), writer.spare_image());
      frames.annotate(image);
      if (job.colors.legend.width > 0)
        image::overlay(image, job.colors.legend, job.colors.legend_x, job.colors.legend_y);
      result.trace_seconds += seconds_since(frame_started);
      result.totals.rays += stats.rays;
      result.totals.primary_rays += stats.primary_rays;
      result.totals.shadow_rays += stats.shadow_rays;
      result.totals.trace_seconds += stats.trace_seconds;
      result.totals.setup_seconds += stats.setup_seconds;
      std::string path = image::expand_frame_pattern(job.pattern, frame);
      writer.push(frame, path, std::move(image));
      result.rendered.push_back(frame);
      if (hooks.frame_rendered) hooks.frame_rendered(frame, path);
    }
    result.error = writer.finish();
    result.encode_seconds = writer.encode_seconds();
    result.wait_seconds = writer.wait_seconds();
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  result.total_seconds = seconds_since(started);
  return result;
}

}  // namespace pace::sequence
