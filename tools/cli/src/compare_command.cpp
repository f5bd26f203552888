// `pace compare A B [options]`: idiff's comparison for frames and frame sequences.
//
// Exit codes are idiff's own (CompareResult in pace/compare/compare.h):
//   0 pass, 1 warning, 2 failure, 3 size mismatch, 4 a file missing or unreadable;
// a sequence exits with its worst frame's code. Bad input — a usage error (an unknown option, a
// missing argument), a malformed --frames list or pattern, --frames for two single files, a --diff
// without a frame token for a sequence — exits with exit_compare_bad_input (5, command.h): it
// cannot share 2 with idiff's "failure".

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "pace/base/input_error.h"
#include "pace/cli/command.h"
#include "pace/compare/compare.h"
#include "pace/compare/compare_report.h"
#include "pace/compare/compare_sequence.h"
#include "pace/image/frame_list.h"

namespace pace::cli {
namespace {

// Where CLI11 stores what it parses; shared with the action, which runs after parsing.
struct CompareArguments {
  compare::SequenceRequest request;
  std::string frame_list;
  float difference_scale = 1;
  CLI::Option* scale_option = nullptr;
  CLI::Option* frames_option = nullptr;
  bool quiet = false;
};

// CLI11 check: empty when `text` is a valid frame list, else the reason.
std::string frame_list_problem(std::string& text) {
  try {
    image::parse_frame_list(text);
    return {};
  } catch (const base::InputError& e) {
    return e.what();
  }
}

// Runs a parsed request: prints one line per frame (only those that do not pass when quiet)
// and the summary to stdout, and returns the exit code.
int run_compare(const compare::SequenceRequest& request, bool quiet) {
  try {
    const compare::SequenceReport sequence =
        compare::compare_sequences(request, [&](const compare::FrameComparison& frame) {
          if (!quiet || frame.report.result != compare::CompareResult::pass)
            fmt::print("{}\n", compare::format_frame_line(frame, request.options));
          std::fflush(stdout);
        });
    if (!sequence.error.empty()) fmt::print(stderr, "pace compare: {}\n", sequence.error);
    fmt::print("{}\n", compare::format_summary(sequence));
    return static_cast<int>(sequence.worst);
  } catch (const base::InputError& e) {
    fmt::print(stderr, "pace compare: {}\n", e.what());
    return exit_compare_bad_input;
  } catch (const std::exception& e) {
    // e.g. a directory that cannot be listed: a file problem, idiff's code 4.
    fmt::print(stderr, "pace compare: {}\n", e.what());
    return static_cast<int>(compare::CompareResult::file_error);
  }
}

}  // namespace

void add_compare_command(CLI::App& app, CommandAction& action) {
  auto arguments = std::make_shared<CompareArguments>();
  compare::CompareOptions& options = arguments->request.options;
  CLI::App* compare = app.add_subcommand(
      "compare",
      "Compare two images or frame sequences as OpenImageIO's idiff does. Exit code: 0 pass, "
      "1 warning, 2 failure, 3 size mismatch, 4 missing or unreadable file (a sequence: its worst frame), "
      "5 bad input or usage error");

  compare
      ->add_option("A", arguments->request.a,
                   "Image file, or frame pattern: ball.####.png ('#' run pads to its length, lone '#' = 4 "
                   "digits), ball.@@.png (one digit per '@'), ball.%04d.png")
      ->required();
  compare->add_option("B", arguments->request.b, "Image file or frame pattern to compare with A")->required();
  arguments->frames_option =
      compare
          ->add_option("--frames", arguments->frame_list,
                       "Frames to compare, e.g. 1-48x2,60 (default: every frame found on either side)")
          ->check(CLI::Validator(frame_list_problem, "FRAMES"));

  auto threshold = [&](const char* name, float& value, const char* help) {
    compare->add_option(name, value, help)->capture_default_str();
  };
  threshold("--fail", options.fail_threshold, "Failure absolute difference threshold");
  threshold("--failrelative", options.fail_relative, "Failure relative threshold");
  threshold("--failpercent", options.fail_percent, "Allow this percentage of failures");
  threshold("--hardfail", options.hard_fail, "Fail if any one pixel exceeds this error");
  compare->add_option("--allowfailures", options.allow_failures,
                      "OK for this number of pixels to fail by any amount")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);  // idiff casts a negative count to a huge unsigned one
  threshold("--warn", options.warn_threshold, "Warning absolute difference threshold");
  threshold("--warnrelative", options.warn_relative, "Warning relative threshold");
  threshold("--warnpercent", options.warn_percent, "Allow this percentage of warnings");
  threshold("--hardwarn", options.hard_warn, "Warn if any one pixel exceeds this error");
  compare->add_flag("-p,--perceptual", options.perceptual, "Also perform the perceptual comparison (Yee's metric)");
  compare->add_option("--diff", options.difference_path,
                      "Write |A-B| for each frame that does not pass (a frame pattern for sequences)");
  arguments->scale_option = compare->add_option(
      "--scale", arguments->difference_scale,
      "Scale the difference image by this factor (default: 1 / max error, so the largest error is 1)");
  compare->add_flag("-q,--quiet", arguments->quiet, "Print only the frames that do not pass, and the summary");

  compare->callback([arguments, &action] {
    compare::SequenceRequest request = arguments->request;
    if (arguments->frames_option->count() > 0) request.frames = image::parse_frame_list(arguments->frame_list);
    if (arguments->scale_option->count() > 0) request.options.difference_scale = arguments->difference_scale;
    const bool quiet = arguments->quiet;
    action = [request, quiet] { return run_compare(request, quiet); };
  });
}

}  // namespace pace::cli
