#pragma once
// The whole `pace` command line as a function: the executable's main() and the command-line tests
// call the same code.

#include <string>
#include <vector>

namespace pace::cli {

// Parses `arguments` (without the program name) and runs the chosen subcommand; `pace` alone
// renders the default preview. Returns the process exit code (command.h): usage errors and
// bad input 2, failures 1; `pace compare` returns idiff's verdicts 0-4 and 5 for bad input.
// Never throws.
int run_command_line(const std::vector<std::string>& arguments);

// The same from main()'s arguments.
int run_command_line(int argc, const char* const* argv);

// "pace <version>"
std::string version_text();

}  // namespace pace::cli
