#pragma once
// The subcommands that read frames or draw pictures (compare, speed, sheet, gif, review, serve,
// movie, retime, farm) need OpenImageIO or libav, which cost a process over half a second to load.
// The `pace` executable holds only the rest (render, export) and loads these from a module when a
// command line names one, asks for the top-level help, or renders with --shading speed
// (docs/executables.md). In-process callers (the tests) link them all: pace_cli, app.h.

#include <functional>
#include <string>
#include <vector>

#include "pace/cli/command.h"
#include "pace/scene/scene.h"
#include "pace/sequence/object_colors.h"

namespace pace::cli {

using AddCommandFunction = void (*)(CLI::App& app, CommandAction& action);

struct ToolCommands {
  struct Named {
    const char* name;
    AddCommandFunction add;
  };
  std::vector<Named> commands;
  // `pace render --shading speed`'s colours and legend (pace_pictures' speed_colors).
  sequence::ObjectColors (*speed_colors)(const scene::Scene& scene, const std::vector<int>& frames, int width,
                                         int height) = nullptr;
};

// Gives the tool commands, loading them the first time; throws std::runtime_error when they
// cannot be had.
using ToolCommandsLoader = std::function<const ToolCommands&()>;

// run_command_line (app.h) with the tool commands from `tools`, which is called only when the
// command line needs one of them.
int run_command_line(const std::vector<std::string>& arguments, const ToolCommandsLoader& tools);

// `pace render`: the speed colours of --shading speed come from `tools`.
void add_render_command(CLI::App& app, CommandAction& action, const ToolCommandsLoader& tools);

// The `pace` executable's loader: dlopen()s the module beside it (<bin>/../lib/pace/pace_tools.so,
// the build tree laid out the same), once.
const ToolCommands& load_tool_module();

// Every tool command linked into this process (pace_cli).
const ToolCommands& linked_tool_commands();

}  // namespace pace::cli
