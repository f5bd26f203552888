#include "pace/cli/render_options.h"

#include <fmt/core.h>

#include "pace/sequence/output_files.h"

namespace pace::cli {

void add_asset_options(CLI::App& command, scene::AssetOptions& options) {
  command.add_option("--camera", options.camera,
                     "glTF assets: the camera node (or camera) to look through; default: the scene's first");
  command.add_option("--animation", options.animation,
                     "glTF assets: play this animation (a name or an index); default: all at once");
  command.add_option("--fps", options.fps, "glTF assets: frames per second; frame n shows t = n / fps (default 24)");
}

void print_warnings(const std::string& command, const scene::Scene& scene) {
  for (const std::string& warning : scene.warnings) fmt::print(stderr, "pace {}: warning: {}\n", command, warning);
}

void add_render_options(CLI::App& command, sequence::RenderRequest& options, OutputOption output) {
  command.add_option("scene", options.scene,
                     "Scene file (JSON) or glTF asset (.gltf, .glb); default: the preview scene, scenes/preview.json");
  command.add_option("--frames", options.frames, "Frames to render, e.g. 1-48x2,60 (default: the scene's range)");
  if (output == OutputOption::pattern) {
    command.add_option("-o,--output", options.output,
                       "Output pattern: #### or # (4 digits), @@@ (a digit each) or %04d; format from the extension "
                       "(.exr, .png). Default: out/<scene>.####.exr");
  }
  command.add_option("--width", options.width, "Image width in pixels (overrides the scene)");
  command.add_option("--height", options.height, "Image height in pixels (overrides the scene)");
  command.add_option("--samples", options.samples, "Samples per pixel (overrides the scene)");
  command.add_option("--threads", options.threads, "Render threads (0: all cores)")->check(CLI::NonNegativeNumber);
  command.add_flag("--skip-existing", options.skip_existing, "Keep frames already written and readable");
  command.add_option("--shutter", options.shutter, "Motion blur shutter interval in frames (0: none)");
  command
      .add_option("--exr-compression", options.exr_compression, "EXR compression: " + sequence::exr_compression_names())
      ->capture_default_str();
  command.add_option("--aov", options.aov,
                     "Passes beside the beauty, comma-separated: depth, normal, motion, cryptomatte (CryptoObject, and "
                     "CryptoMaterial where the scene has materials; EXR output, lossless "
                     "compression; docs/images.md)");
  add_asset_options(command, options.asset);
}

}  // namespace pace::cli
