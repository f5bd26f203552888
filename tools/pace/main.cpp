// pace: motion preview renderer. The command line itself is the pace_cli_core library (tools/cli/);
// the subcommands that need OpenImageIO or libav come from the module pace_tools.so, loaded only
// when the command line asks for one (docs/executables.md).
#include <string>
#include <vector>

#include "pace/cli/tool_commands.h"

int main(int argc, char** argv) {
  return pace::cli::run_command_line(std::vector<std::string>(argv + 1, argv + argc), pace::cli::load_tool_module);
}
