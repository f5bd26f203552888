#include "pace/cli/app.h"

#include <cstdio>
#include <exception>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "pace/base/input_error.h"
#include "pace/cli/command.h"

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
    add_export_command,
    add_retime_command,
    add_farm_command,
};
// clang-format on

// The subcommand given (or being parsed when a usage error stopped the parse); empty for none.
std::string chosen_subcommand(const CLI::App& app) {
  const std::vector<CLI::App*> chosen = app.get_subcommands();
  return chosen.empty() ? std::string() : chosen.front()->get_name();
}

// Prints "pace COMMAND: what" on stderr and returns `code`.
int report(const std::string& command, const std::exception& error, int code) {
  fmt::print(stderr, "{}: {}\n", command.empty() ? "pace" : "pace " + command, error.what());
  return code;
}

}  // namespace

int bad_input_exit_code(const std::string& command) noexcept {
  return command == "compare" ? exit_compare_bad_input : exit_bad_input;
}

int run_action(const std::string& command, const CommandAction& action) {
  try {
    return action();
  } catch (const base::InputError& e) {
    return report(command, e, bad_input_exit_code(command));
  } catch (const std::exception& e) {
    return report(command, e, exit_failure);
  }
}

std::string version_text() { return std::string("pace ") + PACE_VERSION; }

int run_command_line(const std::vector<std::string>& arguments) {
  CLI::App app{"pace: motion preview renderer — render motion curves, measure and compare them", "pace"};
  app.set_version_flag("--version", version_text());
  app.require_subcommand(0, 1);
  // Usage errors are bad input like any other: one line (CLI11 would add "Run with --help ...").
  app.failure_message([](const CLI::App*, const CLI::Error& e) { return fmt::format("pace: {}\n", e.what()); });
  CommandAction action;
  for (const auto add : subcommands) add(app, action);

  try {
    // CLI11 wants the arguments in reverse order when given as a vector.
    app.parse(std::vector<std::string>(arguments.rbegin(), arguments.rend()));
    // No subcommand: `pace` alone renders the default preview, as the README promises.
    if (!action) app.parse(std::vector<std::string>{"render"});
  } catch (const CLI::ParseError& e) {
    // CLI11 reports --help and --version as "errors" with exit code 0, and prints them.
    if (e.get_exit_code() == 0) return app.exit(e);
    // A usage error is bad input, told in one line as every other.
    const std::string command = chosen_subcommand(app);
    const std::string name = command.empty() ? "pace" : "pace " + command;
    fmt::print(stderr, "{}: {} (see {} --help)\n", name, e.what(), name);
    return bad_input_exit_code(command);
  } catch (const base::InputError& e) {
    // A subcommand's callback rejected what it was given.
    return report(chosen_subcommand(app), e, bad_input_exit_code(chosen_subcommand(app)));
  }
  return run_action(chosen_subcommand(app), action);
}

int run_command_line(int argc, const char* const* argv) {
  return run_command_line(std::vector<std::string>(argv + 1, argv + argc));
}

}  // namespace pace::cli
