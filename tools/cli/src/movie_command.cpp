// `pace movie`: a frame sequence (PNG or EXR) as an H.264 MP4 to send and play anywhere, at the
// frames' own rate unless --fps says otherwise.

#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <fmt/core.h>

#include "pace/base/input_error.h"
#include "pace/cli/command.h"
#include "pace/image/frame_rate.h"
#include "pace/image/image_input.h"
#include "pace/image/image_output.h"
#include "pace/pictures/movie_encoder.h"

namespace pace::cli {
namespace {

// The rate the user's first frame records; a frame that cannot be read is the user's bad input.
std::optional<image::FrameRate> recorded_frame_rate(const std::string& path) {
  try {
    return image::read_frame_rate(path);
  } catch (const std::runtime_error& e) {
    throw base::InputError(e.what());
  }
}

struct MovieOptions {
  std::string pattern;
  std::string output;
  std::string frames;
  std::string fps;  // empty: the frames' FramesPerSecond
  int crf = pictures::default_movie_crf;
};

// Bad input throws InputError (exit 2 through run_action); a movie that cannot be encoded or
// written throws std::runtime_error (exit 1).
int run_movie(const MovieOptions& options) {
  if (!image::has_extension(options.output, ".mp4"))
    throw base::InputError(fmt::format("{}: expected an .mp4 file (H.264 in MP4)", options.output));
  const std::vector<pictures::SequenceFrame> frames = pictures::list_sequence(options.pattern, options.frames);
  pictures::MovieSettings settings;
  settings.crf = options.crf;
  if (!options.fps.empty()) {
    settings.rate = image::parse_frame_rate(options.fps);
  } else if (const auto recorded = recorded_frame_rate(frames.front().path)) {
    settings.rate = *recorded;
  } else {
    fmt::print(stderr, "pace movie: {} records no FramesPerSecond: {} fps (give --fps)\n", frames.front().path,
               image::format_frame_rate(settings.rate));
  }
  pictures::write_movie(frames, options.output, settings);
  fmt::print("{}: {} frames at {} fps\n", options.output, frames.size(), image::format_frame_rate(settings.rate));
  return exit_ok;
}

}  // namespace

void add_movie_command(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<MovieOptions>();
  CLI::App* movie = app.add_subcommand("movie", "Make an H.264 MP4 movie of a frame sequence (PNG or EXR)");
  movie->add_option("pattern", options->pattern, "Frame pattern, e.g. out/ball.####.png")->required();
  movie->add_option("-o,--output", options->output, "The movie to write (.mp4)")->required();
  movie->add_option("--frames", options->frames, "Frames to include, e.g. 1-48 (default: every frame on disk)");
  movie->add_option("--fps", options->fps,
                    "Frame rate: 24, 24000/1001, 12.5 ... (default: the frames' FramesPerSecond, else 24)");
  movie->add_option("--crf", options->crf, "Quality: x264's constant rate factor, 0 lossless to 51 worst")
      ->check(CLI::Range(0, pictures::max_movie_crf))
      ->capture_default_str();
  movie->callback([options, &action] { action = [options] { return run_movie(*options); }; });
}

}  // namespace pace::cli
