#include "pace/cli/app.h"

#include <cstdio>
#include <exception>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "pace/cli/command.h"
#include "pace/image/input_error.h"

namespace pace::cli {
namespace {

// The subcommands, in the order `pace --help` lists them. One line each.
// clang-format off
constexpr void (*subcommands[])(CLI::App&, CommandAction&) = {
    add_render_command,
    add_compare_command,
    add_speed_command,
    add_sheet_command,
    add_gif_command,
    add_review_command,
    add_serve_command,
    add_movie_command,
};
// clang-format on

int run_action(const CommandAction& action) {
  try {
    return action();
  } catch (const render::InputError& e) {
    fmt::print(stderr, "pace: {}\n", e.what());
    return exit_bad_input;
  } catch (const std::exception& e) {
    fmt::print(stderr, "pace: {}\n", e.what());
    return exit_failure;
  }
}

}  // namespace

std::string version_text() { return std::string("pace ") + PACE_VERSION; }

int run_command_line(const std::vector<std::string>& arguments) {
  CLI::App app{"pace: motion preview renderer — render motion curves, measure and compare them"};
  app.set_version_flag("--version", version_text());
  app.require_subcommand(0, 1);
  // Usage errors are bad input like any other: one line (CLI11 would add "Run with --help ...").
  app.failure_message([](const CLI::App*, const CLI::Error& e) { return fmt::format("pace: {}\n", e.what()); });
  CommandAction action;
  for (const auto add : subcommands) add(app, action);

  try {
    // CLI11 wants the arguments in reverse order when given as a vector.
    app.parse(std::vector<std::string>(arguments.rbegin(), arguments.rend()));
  } catch (const CLI::ParseError& e) {
    // CLI11 reports --help and --version as "errors" with exit code 0; real usage errors are bad input.
    const int code = app.exit(e);
    return code == 0 ? exit_ok : exit_bad_input;
  }
  if (!action) {
    // No subcommand: `pace` alone renders the default preview, as the README promises.
    app.parse(std::vector<std::string>{"render"});
  }
  return run_action(action);
}

int run_command_line(int argc, const char* const* argv) {
  return run_command_line(std::vector<std::string>(argv + 1, argv + argc));
}

}  // namespace pace::cli
