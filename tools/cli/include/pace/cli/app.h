#pragma once
// The whole `pace` command line as a function, every subcommand linked in (pace_cli): the
// command-line tests and the bad-input catalogue run it in process. The executable runs the same
// code with the tool commands loaded on demand (tool_commands.h).

#include <string>
#include <vector>

namespace pace::cli {

// Parses `arguments` (without the program name) and runs the chosen subcommand; `pace` alone
// renders the default preview. Returns the process exit code (command.h): usage errors and
// bad input 2, failures 1; `pace compare` returns idiff's verdicts 0-4 and 5 for bad input.
// Never throws.
int run_command_line(const std::vector<std::string>& arguments);

// "pace <version>"
std::string version_text();

}  // namespace pace::cli
