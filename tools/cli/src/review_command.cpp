// `pace review`: a scene rendered through the sequence pipeline (or frames already rendered,
// --from) as one self-contained page to watch: a flipbook with a scrubber, the speed graph and
// table of `pace speed`, the strobe image, an onion skin, and with --golden an A/B against golden
// frames with `pace compare`'s verdict per frame. Prints the page's file:// URL.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <unistd.h>

#include "pace/base/input_error.h"
#include "pace/cli/command.h"
#include "pace/cli/page_flags.h"
#include "pace/cli/progress.h"
#include "pace/cli/render_options.h"
#include "pace/image/frame_pattern.h"
#include "pace/image/frame_rate.h"
#include "pace/image/image_input.h"
#include "pace/image/image_output.h"
#include "pace/image/sequence_pattern.h"
#include "pace/pictures/plot_sequence.h"
#include "pace/review/pass_previews.h"
#include "pace/review/review_folder.h"
#include "pace/review/review_page.h"
#include "pace/review/speed_panel.h"
#include "pace/sequence/sequence_render.h"

namespace pace::cli {
namespace {

namespace fs = std::filesystem;
using base::InputError;

struct ReviewOptions {
  sequence::RenderRequest render;
  std::string directory;  // -o DIR
  std::string from;       // frames already rendered, instead of rendering
  std::string golden;     // golden frame pattern
  review::PageOptions page;
  bool quiet = false;
};

// One frame of the review: where its picture comes from (rendered here or --from).
using SourceFrame = review::PassSource;

// Everything checked before any frame is rendered or written.
struct ReviewPlan {
  review::ReviewFolder folder{"."};
  std::optional<sequence::PreparedRender> render;  // the scene, when there is one (always, unless --from alone)
  std::vector<SourceFrame> frames;
  bool render_frames = false;  // false: --from
  std::optional<image::SequencePattern> golden;
};

bool is_exr(const std::string& path) { return image::has_extension(path, ".exr"); }

image::SequencePattern pattern_option(const char* option, const std::string& pattern) {
  try {
    return image::SequencePattern(pattern);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{} {}: {}", option, pattern, e.what()));
  }
}

ReviewPlan plan_review(ReviewOptions options) {
  ReviewPlan plan;
  plan.folder = review::ReviewFolder(options.directory);
  std::optional<image::SequencePattern> from;
  if (!options.from.empty()) {
    from = pattern_option("--from", options.from);
    try {
      for (const pictures::SequenceFrame& frame : pictures::list_sequence(options.from, options.render.frames))
        plan.frames.push_back({frame.frame, frame.path});
    } catch (const std::invalid_argument& e) {
      throw InputError(fmt::format("--from: {}", e.what()));
    }
  }
  if (!options.golden.empty()) plan.golden = pattern_option("--golden", options.golden);

  // Frames are compared like with like: linear EXR with EXR, display-referred PNG with PNG.
  const bool golden_exr = !options.golden.empty() && is_exr(options.golden);
  // Passes (the pass picker) need EXR frames.
  const bool passes = !options.render.aov.empty();
  if (passes && !options.golden.empty() && !golden_exr)
    throw InputError(
        fmt::format("--aov {} and --golden {}: passes are rendered as EXR; compare EXR frames with EXR "
                    "golden frames",
                    options.render.aov, options.golden));
  if (passes && from)
    throw InputError(
        fmt::format("--aov {} and --from {}: --from shows the passes its EXR frames have; --aov renders "
                    "them",
                    options.render.aov, options.from));
  if (from && plan.golden && is_exr(options.from) != golden_exr)
    throw InputError(fmt::format("--golden {} and --from {}: compare EXR frames with EXR, PNG with PNG", options.golden,
                                 options.from));

  plan.render_frames = !from;
  if (plan.render_frames || !options.render.scene.empty()) {
    // The render itself (with its alpha, what golden frames are compared with), beside the frames shown.
    options.render.output = plan.folder.frame_pattern("render", golden_exr || passes ? "exr" : "png");
    plan.render = sequence::prepare_render(options.render);
  }
  if (plan.render_frames) {
    for (const int frame : plan.render->job.frames)
      plan.frames.push_back({frame, image::expand_frame_pattern(plan.render->job.pattern, frame)});
  }
  if (plan.golden) {
    const bool any = std::any_of(plan.frames.begin(), plan.frames.end(),
                                 [&](const SourceFrame& f) { return fs::exists(plan.golden->path_for(f.frame)); });
    if (!any)
      throw InputError(fmt::format("--golden {}: no golden frame for frames {} to {}", options.golden,
                                   plan.frames.front().frame, plan.frames.back().frame));
  }
  return plan;
}

// Renders the frames through the one sequence pipeline. Returns the error, if any.
std::optional<std::string> render_frames(sequence::PreparedRender& prepared, bool quiet) {
  std::unique_ptr<Progress> progress;
  sequence::SequenceHooks hooks;
  hooks.started = [&](int frame_count) {
    progress = std::make_unique<Progress>(frame_count, quiet, isatty(fileno(stderr)) != 0);
  };
  hooks.frame_rendered = [&](int frame, const std::string& path) { progress->frame_done(frame, path); };
  // The scene and its geometry stay for the speed data and the strobe image.
  const sequence::SequenceResult result =
      sequence::render_sequence(prepared.scene, prepared.prototypes, prepared.job, hooks);
  if (progress) progress->finish();
  return result.error;
}

// The speed panel (graph and strobe image) of the scene at the review's frames.
void add_speed(review::ReviewPage& page, const ReviewPlan& plan, const ReviewOptions& options) {
  if (!plan.render) {
    page.speed_note = "no scene given with --from: no speed graph";
    return;
  }
  std::vector<int> frames;
  for (const SourceFrame& f : plan.frames) frames.push_back(f.frame);
  const review::SpeedPanel panel =
      review::measure_speed_panel(plan.render->scene, plan.render->job.scene_label, frames);
  page.speed = panel.graph;
  page.speed_note = panel.note;
  if (review::write_strobe(panel, plan.render->scene, options.page.strobe_every, plan.folder.strobe())) {
    page.strobe = plan.folder.url_of(plan.folder.strobe());
    page.strobe_caption = review::strobe_caption(options.page.strobe_every);
  }
}

image::FrameRate playback_rate(const ReviewPlan& plan) {
  if (plan.render_frames) return image::frame_rate_from_fps(plan.render->scene.fps);
  if (const auto recorded = image::read_frame_rate(plan.frames.front().path)) return *recorded;
  return plan.render ? image::frame_rate_from_fps(plan.render->scene.fps) : image::FrameRate{};
}

int run_review(const ReviewOptions& options) {
  ReviewPlan plan = plan_review(options);  // bad input throws before anything is written
  if (plan.render_frames) {
    if (const auto error = render_frames(*plan.render, options.quiet)) {
      fmt::print(stderr, "pace review: {}\n", *error);
      return exit_failure;
    }
  }

  review::ReviewPage page;
  page.title = plan.render ? plan.render->job.scene_label : options.from;
  page.rate = playback_rate(plan);
  page.onion_frames = options.page.onion;
  {
    // The first frame gives the size; every other frame must have it (else InputError).
    const image::Image first = pictures::read_sequence_frame({plan.frames.front().frame, plan.frames.front().path});
    page.width = first.width;
    page.height = first.height;
    // Read before anything is written: a frame without the first's passes is bad input.
    page.passes = review::pass_previews_json(plan.frames, page.width, page.height);
    for (const SourceFrame& source : plan.frames) {
      review::ReviewFrame frame{source.frame, {}, {}};
      const std::string shown = plan.folder.frame_path("frame", source.frame);
      review::write_display_frame(source.path, shown, page.width, page.height);
      frame.image = plan.folder.url_of(shown);
      page.frames.push_back(std::move(frame));
    }
  }

  add_speed(page, plan, options);
  if (plan.golden) {
    page.golden = review::GoldenSettings{options.golden, compare::golden_compare_options()};
    int failed = 0;
    for (std::size_t i = 0; i < plan.frames.size(); ++i) {
      const SourceFrame& source = plan.frames[i];
      page.frames[i].golden = review::compare_with_golden(plan.folder, source.frame, source.path,
                                                          plan.golden->path_for(source.frame), page.golden->options);
      if (page.frames[i].golden->report.result >= compare::CompareResult::failure) ++failed;
    }
    fmt::print(stderr, "pace review: golden {}: {} of {} frames fail\n", options.golden, failed, plan.frames.size());
  }
  review::write_review_page(plan.folder, page);
  fmt::print("{}\n", review::file_url(plan.folder.page()));
  return exit_ok;
}

}  // namespace

void add_review_command(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<ReviewOptions>();
  CLI::App* review = app.add_subcommand(
      "review", "Render a scene (or take rendered frames) into a page to watch: flipbook, speed graph, golden A/B");
  add_render_options(*review, options->render, OutputOption::chosen_by_command);
  review->add_option("-o,--output", options->directory, "The folder to write the page into (DIR/index.html)")
      ->required();
  review->add_option("--from", options->from,
                     "Frames already rendered (a pattern, e.g. out/ball.####.exr) instead of rendering; with a "
                     "scene, its speed graph too");
  review->add_option("--golden", options->golden,
                     "Golden frames to compare with (a pattern): G toggles golden / current / difference");
  add_page_options(*review, options->page);
  review->add_flag("--quiet", options->quiet, "No progress output");
  review->callback([options, &action] { action = [options] { return run_review(*options); }; });
}

}  // namespace pace::cli
