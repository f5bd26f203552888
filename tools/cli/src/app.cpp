#include "pace/cli/app.h"

#include <cstdio>
#include <exception>
#include <string_view>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "pace/base/input_error.h"
#include "pace/cli/command.h"
#include "pace/cli/tool_commands.h"

namespace pace::cli {
namespace {

// The subcommands, in the order `pace --help` lists them. render and export are this library's
// own; the others are tool commands (tool_commands.h), there when the command line needs them.
constexpr std::string_view subcommand_order[] = {
    "render", "compare", "speed", "sheet", "gif", "review", "serve", "movie", "export", "retime", "farm",
};

bool is_core_command(std::string_view name) { return name == "render" || name == "export"; }

// Whether the command line needs the tool commands: its subcommand (the first argument that is not
// an option: the top level takes only --help and --version) is not the core's own, or it asks for
// the top-level help, which lists every subcommand. An unknown name loads them too, so that its
// error reads as it always has.
bool needs_tool_commands(const std::vector<std::string>& arguments) {
  for (const std::string& argument : arguments) {
    if (argument == "--help" || argument == "-h") return true;
    if (!argument.starts_with('-')) return !is_core_command(argument);
  }
  return false;  // `pace` alone renders; `pace --version`
}

void add_subcommands(CLI::App& app, CommandAction& action, const ToolCommands* tools,
                     const ToolCommandsLoader& load_tools) {
  for (const std::string_view name : subcommand_order) {
    if (name == "render") {
      add_render_command(app, action, load_tools);
    } else if (name == "export") {
      add_export_command(app, action);
    } else if (tools != nullptr) {
      for (const ToolCommands::Named& command : tools->commands)
        if (name == command.name) command.add(app, action);
    }
  }
}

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

int run_command_line(const std::vector<std::string>& arguments, const ToolCommandsLoader& load_tools) {
  const ToolCommands* tools = nullptr;
  if (needs_tool_commands(arguments)) {
    try {
      tools = &load_tools();
    } catch (const std::exception& e) {
      return report("", e, exit_failure);
    }
  }
  CLI::App app{"pace: motion preview renderer — render motion curves, measure and compare them", "pace"};
  app.set_version_flag("--version", version_text());
  app.require_subcommand(0, 1);
  // Usage errors are bad input like any other: one line (CLI11 would add "Run with --help ...").
  app.failure_message([](const CLI::App*, const CLI::Error& e) { return fmt::format("pace: {}\n", e.what()); });
  CommandAction action;
  add_subcommands(app, action, tools, load_tools);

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

}  // namespace pace::cli
