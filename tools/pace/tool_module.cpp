// pace_tools.so: the subcommands that need OpenImageIO or libav, which the `pace` executable
// (main.cpp) loads when a command line asks for one (pace/cli/tool_commands.h).
#include "pace/cli/tool_commands.h"

extern "C" const pace::cli::ToolCommands* pace_tool_commands() { return &pace::cli::linked_tool_commands(); }
