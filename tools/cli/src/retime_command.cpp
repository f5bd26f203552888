// `pace retime`: a glTF node's motion retimed by distance — constant speed, an ease, or
// distance-time knots — with the rest of the file kept (docs/gltf-export.md, "pace retime").
// It prints the node's length, mean speed, cv of its per-frame steps and worst frame before and
// after, both measured as `pace speed` measures them (measure::retime_with_figures: the before from
// the one read of the input, the after from the bytes written). The output may not be the input (see
// check_output_is_not_input).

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
#include "pace/export/gltf_retime.h"
#include "pace/export/retime_timing.h"
#include "pace/measure/retime_figures.h"
#include "pace/scene/asset_scene.h"

namespace pace::cli {
namespace {

struct RetimeOptions {
  std::string asset;
  std::string node;
  std::string output;
  // A timing word, and distance-time's knots.
  std::vector<std::string> timing{
      std::string(anim::distance_timing_kind_name(anim::DistanceTimingKind::constant_speed))};
  std::optional<std::string> ease;  // default: sine
  std::optional<double> ease_in, ease_out;
  std::string frames;  // "A-B"; empty: the node's animated range
  std::optional<double> fps;
  bool with_children = false;
  std::string scope;  // empty: unspecified
  std::string animation;
  bool quiet = false;
};

[[noreturn]] void bad_option(const std::string& option, const std::string& what) {
  throw base::InputError(fmt::format("{}: {}", option, what));
}

double number_in(const std::string& option, const std::string& text, double low, double high) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !(value >= low && value <= high))
    bad_option(option, fmt::format("\"{}\": expected a number from {} to {}", text, low, high));
  return value;
}

// "0:0,12:0.3,48:1": (frame, fraction of the length) knots.
std::vector<anim::DistanceKnot> parse_knots(const std::string& text) {
  const std::string option = "--timing distance-time";
  std::vector<anim::DistanceKnot> knots;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos) {
      bad_option(option, fmt::format("knot {} \"{}\": expected FRAME:DISTANCE (a fraction of the length), e.g. "
                                     "0:0,12:0.3,48:1",
                                     knots.size(), item));
    }
    knots.push_back(
        {number_in(option, item.substr(0, colon), -1e6, 1e6), number_in(option, item.substr(colon + 1), 0, 1)});
    start = comma + 1;
  }
  return knots;
}

// The words as the export library checks them for the command line and the module alike.
exporter::RetimeTiming parse_timing(const RetimeOptions& options) {
  if (options.timing.empty() || options.timing.size() > 2) bad_option("--timing", "expected a timing word");
  exporter::RetimeTimingWords words{options.timing[0], options.ease, options.ease_in, options.ease_out, std::nullopt};
  // Knots are read only for distance-time; given to another type, the library refuses them by name.
  if (options.timing.size() == 2) {
    const bool distance_time =
        options.timing[0] == anim::distance_timing_kind_name(anim::DistanceTimingKind::distance_curve);
    words.knots = distance_time ? parse_knots(options.timing[1]) : std::vector<anim::DistanceKnot>{};
  }
  return exporter::retime_timing_from(words);
}

// "A-B": the frames retimed.
std::pair<int, int> parse_frames(const std::string& text) {
  const std::size_t dash = text.find('-', 1);
  if (dash == std::string::npos) bad_option("--frames", fmt::format("\"{}\": expected A-B, e.g. 0-48", text));
  const double a = number_in("--frames", text.substr(0, dash), -1e6, 1e6);
  const double b = number_in("--frames", text.substr(dash + 1), -1e6, 1e6);
  if (a != static_cast<int>(a) || b != static_cast<int>(b) || !(b > a))
    bad_option("--frames", fmt::format("\"{}\": expected whole frames A-B with B after A", text));
  return {static_cast<int>(a), static_cast<int>(b)};
}

// The output may not be the input, by the same name or through another (a symlink, a hard link):
// the retime replaces the node's keys, and the original ones are what an animator edits and what
// the "before" compares with. Writing over them is refused rather than done.
void check_output_is_not_input(const RetimeOptions& options) {
  std::error_code error;
  if (!std::filesystem::equivalent(options.asset, options.output, error) || error) return;
  throw base::InputError(
      fmt::format("{}: -o {} is this file; pace retime does not write over its input (its "
                  "original keys would be lost): name another output",
                  options.asset, options.output));
}

void print_measures(const char* when, const measure::ObjectSpeed& speed) {
  fmt::print(
      "  {:<7}length {:.6g}, mean speed {:.6g} per frame, cv of steps {:.3g}, worst frame {}-{} ({:+.3g}% "
      "from the mean)\n",
      when, speed.length, speed.summary.mean_step, speed.summary.cv, speed.summary.max_deviation_from,
      speed.summary.max_deviation_to, 100 * speed.summary.max_deviation);
}

int run_retime(const RetimeOptions& options) {
  // Everything that can be wrong with the input is found before anything is written.
  exporter::RetimeRequest request;
  request.input = options.asset;
  request.node = options.node;
  request.animation = options.animation;
  request.with_children = options.with_children;
  try {
    request.timing = parse_timing(options);
    if (!options.scope.empty()) request.scope = exporter::retime_scope_from(options.scope, "--scope");
    if (!options.frames.empty()) std::tie(request.first_frame, request.last_frame) = parse_frames(options.frames);
  } catch (const base::InputError& e) {
    throw base::InputError(fmt::format("{}: {}", options.asset, e.what()));  // the options for this file
  }
  request.fps = options.fps.value_or(scene::default_asset_fps);
  check_output_is_not_input(options);
  const exporter::GltfContainer container = exporter::gltf_container_for(options.output);
  // Retimed and measured (before from the one read of the input, after from the bytes written), and
  // refused, with nothing written, where the unspecified scope cannot change the node's world speed.
  const measure::RetimeFigures figures = measure::retime_with_figures(request, container, options.output);
  const exporter::RetimeResult& result = figures.result;
  exporter::write_gltf_output(options.output, result.bytes);
  for (const std::string& note : result.notes) fmt::print(stderr, "pace retime: note: {}\n", note);
  if (!options.quiet) {
    fmt::print("{}: node \"{}\", frames {}-{}: {} channel(s) retimed, {} keys ({} bytes)\n", options.output,
               result.node_name, result.first_frame, result.last_frame, result.channels, result.keys,
               result.bytes.size());
    print_measures("before", figures.before);
    print_measures("after", figures.after);
  }
  return exit_ok;
}

}  // namespace

void add_retime_command(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<RetimeOptions>();
  CLI::App* command = app.add_subcommand(
      "retime",
      "Retime a glTF node's motion by distance (constant speed, an ease, distance-time knots); the rest of "
      "the file is kept");
  command->add_option("asset", options->asset, "glTF asset (.gltf, .glb)")->required();
  command->add_option("--node", options->node, "The node to retime (its name, or name#index; see docs/gltf.md)")
      ->required();
  command->add_option("-o,--output", options->output, "Output file: .glb, or .gltf (one file, buffer inside)")
      ->required();
  command
      ->add_option("--timing", options->timing,
                   "constant-speed (default), ease-in-out, or distance-time KNOTS (FRAME:FRACTION,..., e.g. "
                   "0:0,12:0.3,48:1)")
      ->expected(1, 2);
  command->add_option("--ease", options->ease, "ease-in-out: sine (default) or constant-acceleration");
  command->add_option("--ease-in", options->ease_in,
                      fmt::format("constant-acceleration: fraction of the frames speeding up (default {})",
                                  anim::default_ease_fraction));
  command->add_option("--ease-out", options->ease_out,
                      fmt::format("constant-acceleration: fraction of the frames slowing down (default {})",
                                  anim::default_ease_fraction));
  command->add_option("--frames", options->frames, "Frames A-B to retime (default: the node's animated range)");
  command->add_option("--fps", options->fps, "Frames per second; frame n is t = n / fps (default 24)");
  command->add_flag("--with-children", options->with_children, "The node's descendants follow the same warp");
  command->add_option("--scope", options->scope,
                      "animation: the warp from the node's world path, followed by every channel of the "
                      "animations that move it; node: its own channels, its path in its parent's space. Default: "
                      "node, refused where that cannot change its world speed");
  command->add_option("--animation", options->animation,
                      "Only this animation (a name or an index); default: all of them, as played together");
  command->add_flag("--quiet", options->quiet, "Print nothing but notes");
  command->callback([options, &action] { action = [options] { return run_retime(*options); }; });
}

}  // namespace pace::cli
