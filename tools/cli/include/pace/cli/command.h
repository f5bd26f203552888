#pragma once
// Each `pace` subcommand lives in its own file and registers itself here: it adds its
// options to the CLI11 app and, when chosen, sets `action` to run it (render, which may need the
// tool commands' speed colours: tool_commands.h).

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace pace::cli {

// Exit codes shared by every subcommand. `pace compare` returns idiff's verdicts 0-4 instead
// (CompareResult in compare.h), so its bad input has a code of its own.
enum ExitCode : int {
  exit_ok = 0,
  exit_failure = 1,            // rendering or writing failed, a check did not pass, or pace itself is at fault
  exit_bad_input = 2,          // the scene, an option or an input file is malformed (a usage error too)
  exit_compare_bad_input = 5,  // `pace compare`'s bad input and usage errors: its 2 means "failure"
};

// The chosen subcommand's work, returning the process exit code.
using CommandAction = std::function<int()>;

// The exit code for bad input to `command` (a subcommand's name): exit_bad_input, or
// exit_compare_bad_input for "compare".
int bad_input_exit_code(const std::string& command) noexcept;

// Runs `command`'s action and returns its exit code. What escapes it is printed as one line,
// "pace COMMAND: what", and becomes bad_input_exit_code(command) for a base::InputError (the
// user's mistake: SceneError included) and exit_failure for any other exception, so that a fault
// of pace's own — a renderer's std::invalid_argument, say — is never reported as the user's.
int run_action(const std::string& command, const CommandAction& action);

void add_compare_command(CLI::App& app, CommandAction& action);
void add_speed_command(CLI::App& app, CommandAction& action);
void add_sheet_command(CLI::App& app, CommandAction& action);
void add_gif_command(CLI::App& app, CommandAction& action);
void add_review_command(CLI::App& app, CommandAction& action);
void add_serve_command(CLI::App& app, CommandAction& action);
void add_movie_command(CLI::App& app, CommandAction& action);
void add_export_command(CLI::App& app, CommandAction& action);
void add_retime_command(CLI::App& app, CommandAction& action);
void add_farm_command(CLI::App& app, CommandAction& action);

}  // namespace pace::cli
