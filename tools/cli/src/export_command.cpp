// `pace export`: a scene as a glTF 2.0 asset (.gltf or .glb) that Blender, three.js and game
// engines play as it is — meshes, materials, the camera, lights and every motion baked to keys at
// each frame (docs/gltf-export.md).

#include <cstdio>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "pace/base/input_error.h"
#include "pace/cli/command.h"
#include "pace/cli/render_options.h"
#include "pace/export/gltf_export.h"
#include "pace/scene/scene_loader.h"

namespace pace::cli {
namespace {

struct ExportOptions {
  std::string scene;
  std::string output;
  bool quiet = false;
  scene::AssetOptions asset;  // a glTF asset as the scene: --camera, --animation, --fps
};

int run_export(const ExportOptions& options) {
  // Everything that can be wrong with the input is found before anything is written.
  const exporter::GltfContainer container = exporter::gltf_container_for(options.output);
  const scene::Scene scene = scene::load_scene(options.scene, options.asset);
  const exporter::GltfExport exported = exporter::export_gltf(scene, container);
  exporter::write_gltf_output(options.output, exported.bytes);
  for (const std::string& note : exported.notes) fmt::print(stderr, "pace export: note: {}\n", note);
  if (!options.quiet) {
    fmt::print("{}: {} nodes, {} triangles, {} animated channels x {} keys ({} bytes)\n", options.output,
               exported.nodes, exported.triangles, exported.animated_channels, exported.keys_per_channel,
               exported.bytes.size());
  }
  return exit_ok;
}

}  // namespace

void add_export_command(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* command =
      app.add_subcommand("export",
                         "Write a scene as glTF 2.0 (.gltf or .glb): meshes, materials, camera, lights, "
                         "every motion baked to keys at each frame");
  command->add_option("scene", options->scene, "Scene file (JSON), or a glTF asset (.gltf, .glb)")->required();
  command->add_option("-o,--output", options->output, "Output file: .gltf (one file, buffer inside) or .glb")
      ->required();
  add_asset_options(*command, options->asset);
  command->add_flag("--quiet", options->quiet, "Print nothing but notes about what glTF cannot hold");
  command->callback([options, &action] { action = [options] { return run_export(*options); }; });
}

}  // namespace pace::cli
