#pragma once
// The one sequence pipeline: for each frame, evaluate the scene, trace it, and hand the image to a
// writer thread that encodes it and writes it atomically while the next frame renders. `pace
// render`, `pace review`, `pace serve` and the tasks of `pace farm` all render through here.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pace/image/image_output.h"
#include "pace/scene/scene.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/sequence/object_colors.h"
#include "pace/trace/render_stats.h"
#include "pace/trace/renderer.h"

namespace pace::sequence {

struct SequenceJob {
  std::vector<int> frames;  // ascending; checked with check_output_pattern() beforehand
  std::string pattern;      // output pattern (pace/image/frame_pattern.h)
  trace::RenderSettings settings;
  image::AovSelection aovs;  // passes beside the beauty (EXR only, checked by prepare_render)
  image::ExrCompression compression = image::ExrCompression::zip;
  bool skip_existing = false;  // keep frames already complete on disk
  std::string scene_label;     // the scene as the user named it, for the files' pace:scene_file
  ObjectColors colors;         // empty: shaded by lights and materials; else flat colours and a legend
};

// Optional hooks into the pipeline.
struct SequenceHooks {
  // Before the first frame, with the number of frames that will be rendered.
  std::function<void(int frame_count)> started;
  // On the calling thread, once a frame is traced and queued for writing.
  std::function<void(int frame, const std::string& path)> frame_rendered;
  // On the writer thread, once a frame's file is complete on disk.
  std::function<void(int frame, const std::string& path)> frame_written;
  // Asked before each frame; true stops the sequence after the frames already queued are written.
  std::function<bool()> cancel_requested;
};

struct SequenceResult {
  std::vector<int> rendered;    // frames traced (and written, unless `error`)
  int kept = 0;                 // frames left as they were on disk (skip_existing)
  trace::FrameStats totals;     // rays of every rendered frame
  double trace_seconds = 0;     // evaluating and tracing, summed over frames
  double total_seconds = 0;     // wall time of the whole call
  double evaluate_seconds = 0;  // of trace_seconds: evaluating the scene (motions, skins) per frame
  double encode_seconds = 0;    // on the writer thread, beside the rendering: encoding and writing files
  double wait_seconds = 0;      // the rendering waiting for the writer (its queue full)
  bool cancelled = false;
  std::optional<std::string> error;  // the first rendering or writing failure
};

// Renders `job.frames` of `scene` (whose geometry is `prototypes`, from build_prototypes()).
// Temporary files of killed renders in the output directory are removed first. Never throws for
// a failing frame: the result carries the error, and only complete frames are ever on disk.
SequenceResult render_sequence(const scene::Scene& scene, scene::ScenePrototypes prototypes, const SequenceJob& job,
                               const SequenceHooks& hooks = {});

}  // namespace pace::sequence
