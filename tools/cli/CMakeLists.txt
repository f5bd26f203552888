# pace_cli: the `pace` subcommands, one file each — option binding (CLI11), the call into a
# capability library, and the exit code (command.h: the one mapping of errors to exit codes). The
# executable (tools/pace/main.cpp) and the command-line tests link it (each source compiled once).
pace_add_library(pace_cli
  SOURCES src/app.cpp src/compare_command.cpp src/export_command.cpp src/farm_command.cpp src/gif_command.cpp
          src/movie_command.cpp src/progress.cpp src/render_command.cpp src/render_options.cpp
          src/retime_command.cpp src/review_command.cpp src/serve_command.cpp src/serve_edit_routes.cpp src/sheet_command.cpp
          src/speed_command.cpp
  # Public: the headers expose CLI11 (command.h) and the render request (render_options.h).
  PUBLIC pace_sequence CLI11::CLI11
  PRIVATE pace_review pace_farm pace_pictures pace_compare pace_measure pace_export pace_scene pace_trace
          pace_image pace_image_input pace_anim pace_version nlohmann_json::nlohmann_json fmt::fmt)

# pace serve: cpp-httplib (Debian's, through pkg-config).
find_package(PkgConfig REQUIRED)
pkg_check_modules(httplib REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(pace_cli PRIVATE PkgConfig::httplib)
