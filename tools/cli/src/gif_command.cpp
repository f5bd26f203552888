// `pace gif`: a frame sequence as one animated GIF (pace/pictures/animated_gif.h), for a preview that
// plays anywhere — in a browser, a chat, a review page.

#include <memory>
#include <string>

#include "pace/cli/command.h"
#include "pace/image/image_output.h"
#include "pace/pictures/animated_gif.h"

namespace pace::cli {
namespace {

struct GifOptions {
  std::string pattern;
  std::string output;
  std::string frames;
  double fps = image::default_fps;
};

int run_gif(const GifOptions& options) {
  // Bad input throws base::InputError (exit 2, run_action), failing to write anything else (exit 1).
  pictures::check_gif_fps(options.fps);
  pictures::write_animated_gif(pictures::list_sequence(options.pattern, options.frames), options.output, options.fps);
  return exit_ok;
}

}  // namespace

void add_gif_command(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<GifOptions>();
  CLI::App* gif = app.add_subcommand("gif", "Make an animated GIF of a frame sequence");
  gif->add_option("pattern", options->pattern, "Frame pattern, e.g. out/ball.####.png")->required();
  gif->add_option("-o,--output", options->output, "The GIF to write")->required();
  gif->add_option("--frames", options->frames, "Frames to include, e.g. 1-48x2 (default: every frame on disk)");
  gif->add_option("--fps", options->fps, "Playback rate in frames per second (GIF stores 1/100 s delays)")
      ->capture_default_str();
  gif->callback([options, &action] { action = [options] { return run_gif(*options); }; });
}

}  // namespace pace::cli
