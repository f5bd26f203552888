// pace: motion preview renderer. One executable, one subcommand per job.
#include <cstdio>
#include <exception>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "command.h"

int main(int argc, char** argv) {
  CLI::App app{"pace: motion preview renderer — render motion curves, measure and compare them"};
  app.set_version_flag("--version", std::string("pace ") + PACE_VERSION);
  app.require_subcommand(0, 1);

  pace::cli::CommandAction action;
  pace::cli::add_render_command(app, action);
  pace::cli::add_compare_command(app, action);
  pace::cli::add_speed_command(app, action);
  pace::cli::add_sheet_command(app, action);
  pace::cli::add_gif_command(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints help/version as "errors" with exit code 0; real usage errors are bad input.
    const int code = app.exit(e);
    return code == 0 ? pace::cli::exit_ok : pace::cli::exit_bad_input;
  }
  if (!action) {
    // No subcommand: `pace` alone renders the default preview, as the README promises.
    app.parse(std::vector<std::string>{"render"});
  }
  try {
    return action();
  } catch (const std::exception& e) {
    fmt::print(stderr, "pace: {}\n", e.what());
    return pace::cli::exit_failure;
  }
}
