// The `pace` executable's loader of the tool commands: the module pace_tools.so, found from the
// executable's own path the way the default scene is (tools/CMakeLists.txt lays the build tree out
// as an install: <bin>/../<libdir>/pace/pace_tools.so).

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>

#include <fmt/core.h>

#include "pace/base/running_executable.h"
#include "pace/cli/tool_commands.h"

namespace pace::cli {
namespace {

namespace fs = std::filesystem;

// The name the module exports its table under (tools/pace/tool_module.cpp).
constexpr const char* tool_module_entry = "pace_tool_commands";

const ToolCommands& open_tool_module() {
  const fs::path module = (base::running_executable().parent_path() / PACE_TOOL_MODULE).lexically_normal();
  // RTLD_LOCAL: the module's copies of pace's libraries stay its own.
  void* handle = ::dlopen(module.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) throw std::runtime_error(fmt::format("cannot load the tool commands: {}", ::dlerror()));
  using Entry = const ToolCommands* (*)();
  const auto entry = reinterpret_cast<Entry>(::dlsym(handle, tool_module_entry));
  if (entry == nullptr)
    throw std::runtime_error(fmt::format("{}: no {}: {}", module.string(), tool_module_entry, ::dlerror()));
  return *entry();
}

}  // namespace

const ToolCommands& load_tool_module() {
  // Loaded once; never unloaded (its code runs until the process ends).
  static const ToolCommands& commands = open_tool_module();
  return commands;
}

}  // namespace pace::cli
