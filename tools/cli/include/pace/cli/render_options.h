#pragma once
// The options of every command that renders frames (`pace render`, and the commands built on the
// sequence pipeline), declared once: their CLI11 flags, their checks, and the prepared job.

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "pace/scene/asset_scene.h"
#include "pace/scene/scene.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/sequence/sequence_render.h"

namespace pace::cli {

struct RenderOptions {
  std::string scene;   // empty: the default preview scene
  std::string frames;  // frame list, e.g. "1-48x2,60"; empty: the scene's range
  std::string output;  // pattern; empty: out/<scene name>.####.exr
  std::optional<int> width, height, samples;
  int threads = 0;  // 0: all cores
  bool skip_existing = false;
  std::optional<double> shutter;  // frames
  std::string exr_compression = "zip";
  render::AssetOptions asset;  // glTF assets: --camera, --animation, --fps (docs/gltf.md)
};

// Whether the command takes the output pattern (-o, --output) from the user, or chooses it itself
// (`pace review` and `pace serve` write their frames where their page finds them).
enum class OutputOption { pattern, chosen_by_command };

// Adds the scene argument and every option above to `command`.
void add_render_options(CLI::App& command, RenderOptions& options, OutputOption output = OutputOption::pattern);

// Adds --camera NAME, --animation NAME|INDEX and --fps F (glTF assets only) to `command`.
void add_asset_options(CLI::App& command, render::AssetOptions& options);

// Prints the scene's warnings on stderr, one line each: "pace COMMAND: warning: ...".
void print_warnings(const std::string& command, const render::Scene& scene);

// The options as `pace render` arguments (scene first, then each option that was set), so another
// process — a farm task — renders exactly the same frames. `frames` replaces the frame list.
std::vector<std::string> render_arguments(const RenderOptions& options, const std::string& frames);

// A render ready to run: the scene loaded, its geometry built, every option checked.
struct PreparedRender {
  std::string scene_file;  // where the scene was read from
  render::Scene scene;
  render::ScenePrototypes prototypes;
  render::SequenceJob job;
};

// Loads the scene and checks every option, before any frame is rendered. Throws render::InputError
// (render::SceneError included) naming what is wrong.
PreparedRender prepare_render(const RenderOptions& options);

// Width and height 1..max_image_side, samples 1..max_samples, shutter 0..max_shutter frames
// (pace/trace/render_limits.h). Throws render::InputError.
void check_image_settings(int width, int height, int samples, double shutter);

// Every frame of the scene's range, first to last.
std::vector<int> scene_frame_range(const render::Scene& scene);

// A --frames list ("1-48x2,60"), or the scene's range when `spec` is empty. Throws
// render::InputError naming the option.
std::vector<int> frames_option(const std::string& spec, const render::Scene& scene);

}  // namespace pace::cli
