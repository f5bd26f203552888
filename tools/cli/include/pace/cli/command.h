#pragma once
// Each `pace` subcommand lives in its own file and registers itself here: it adds its
// options to the CLI11 app and, when chosen, sets `action` to run it.

#include <functional>

#include <CLI/CLI.hpp>

namespace pace::cli {

// Exit codes shared by every subcommand (compare uses idiff's own, see compare_command.h).
enum ExitCode : int {
  exit_ok = 0,
  exit_failure = 1,    // rendering or writing failed, or a check did not pass
  exit_bad_input = 2,  // the scene, an option or an input file is malformed
};

// The chosen subcommand's work, returning the process exit code.
using CommandAction = std::function<int()>;

void add_render_command(CLI::App& app, CommandAction& action);
void add_compare_command(CLI::App& app, CommandAction& action);
void add_speed_command(CLI::App& app, CommandAction& action);
void add_sheet_command(CLI::App& app, CommandAction& action);
void add_gif_command(CLI::App& app, CommandAction& action);
void add_review_command(CLI::App& app, CommandAction& action);
void add_serve_command(CLI::App& app, CommandAction& action);
void add_movie_command(CLI::App& app, CommandAction& action);

}  // namespace pace::cli
