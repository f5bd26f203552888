// Every tool command linked into this process: what the module `pace` loads on demand holds
// (tools/pace/tool_module.cpp), and what the in-process callers of run_command_line() get.

#include "pace/cli/tool_commands.h"
#include "pace/cli/app.h"
#include "pace/pictures/speed_shading.h"

namespace pace::cli {

const ToolCommands& linked_tool_commands() {
  static const ToolCommands commands{
      {
          {"compare", add_compare_command},
          {"speed", add_speed_command},
          {"sheet", add_sheet_command},
          {"gif", add_gif_command},
          {"review", add_review_command},
          {"serve", add_serve_command},
          {"movie", add_movie_command},
          {"retime", add_retime_command},
          {"farm", add_farm_command},
      },
      pictures::speed_colors,
  };
  return commands;
}

int run_command_line(const std::vector<std::string>& arguments) {
  return run_command_line(arguments, linked_tool_commands);
}

}  // namespace pace::cli
