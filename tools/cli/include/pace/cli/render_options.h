#pragma once
// The options of every command that renders frames (`pace render`, and the commands built on the
// sequence pipeline), declared once: their CLI11 flags bound to a sequence::RenderRequest
// (pace/sequence/render_request.h), which the libraries take.

#include <string>

#include <CLI/CLI.hpp>

#include "pace/scene/asset_scene.h"
#include "pace/scene/scene.h"
#include "pace/sequence/render_request.h"

namespace pace::cli {

// Whether the command takes the output pattern (-o, --output) from the user, or chooses it itself
// (`pace review` and `pace serve` write their frames where their page finds them).
enum class OutputOption { pattern, chosen_by_command };

// Adds the scene argument and an option for each of the request's values to `command`.
void add_render_options(CLI::App& command, sequence::RenderRequest& request,
                        OutputOption output = OutputOption::pattern);

// Adds --camera NAME, --animation NAME|INDEX and --fps F (glTF assets only) to `command`.
void add_asset_options(CLI::App& command, scene::AssetOptions& options);

// Prints the scene's warnings on stderr, one line each: "pace COMMAND: warning: ...".
void print_warnings(const std::string& command, const scene::Scene& scene);

}  // namespace pace::cli
