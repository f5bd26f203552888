# pace_cli_core: the command line's machinery (app.cpp: parsing, the one error → exit-code mapping in
# command.h) and the subcommands that need neither OpenImageIO nor libav — render and export — with
# the loader of the rest (tool_module.cpp). The `pace` executable links only this.
pace_add_library(pace_cli_core
  SOURCES src/app.cpp src/export_command.cpp src/progress.cpp src/render_command.cpp src/render_options.cpp
          src/tool_module.cpp
  # Public: the headers expose CLI11 (command.h), the render request (render_options.h) and the
  # speed colours' types (tool_commands.h).
  PUBLIC pace_sequence pace_scene CLI11::CLI11
  PRIVATE pace_export pace_trace pace_image pace_anim pace_version nlohmann_json::nlohmann_json fmt::fmt
          ${CMAKE_DL_LIBS})
# Where the module is, from the executable's directory (tools/CMakeLists.txt puts it there).
target_compile_definitions(pace_cli_core PRIVATE PACE_TOOL_MODULE="${PACE_TOOL_MODULE_FROM_BINDIR}")

# pace_cli: every other `pace` subcommand, one file each — option binding (CLI11), the call into a
# capability library — and the table of them (tool_commands.cpp): what the module pace_tools.so
# holds and what the command-line tests run in process (app.h's run_command_line).
pace_add_library(pace_cli
  SOURCES src/compare_command.cpp src/farm_command.cpp src/gif_command.cpp src/movie_command.cpp
          src/retime_command.cpp src/review_command.cpp src/serve_command.cpp src/serve_edit_routes.cpp src/sheet_command.cpp
          src/speed_command.cpp src/tool_commands.cpp
  PUBLIC pace_cli_core pace_sequence CLI11::CLI11
  PRIVATE pace_review pace_farm pace_pictures pace_compare pace_measure pace_export pace_scene pace_trace
          pace_image pace_image_input pace_anim nlohmann_json::nlohmann_json fmt::fmt)

# pace serve: cpp-httplib (Debian's, through pkg-config).
find_package(PkgConfig REQUIRED)
pkg_check_modules(httplib REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(pace_cli PRIVATE PkgConfig::httplib)
