# tools: the `pace` command line. One executable, one file per subcommand.
add_executable(pace)
set(pace_cli_sources
  pace/main.cpp
  pace/output_check.cpp
  pace/progress.cpp
  pace/render_command.cpp
  pace/scene_path.cpp
)
set(pace_compare_sources
  pace/compare.cpp
  pace/compare_command.cpp
  pace/compare_frame_pattern.cpp
  pace/compare_report.cpp
  pace/compare_sequence.cpp
)
# speed: `pace speed` (numbers, speed graph, strobe image), `pace sheet`, `pace gif`.
set(pace_speed_sources
  pace/gif_command.cpp
  pace/plot_canvas.cpp
  pace/plot_sequence.cpp
  pace/plot_speed.cpp
  pace/sheet_command.cpp
  pace/speed_command.cpp
  pace/speed_report.cpp
  pace/speed_samples.cpp
  pace/strobe_image.cpp
)
target_sources(pace PRIVATE ${pace_cli_sources} ${pace_compare_sources} ${pace_speed_sources})
target_compile_definitions(pace PRIVATE PACE_VERSION="${PROJECT_VERSION}"
  PACE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
target_link_libraries(pace PRIVATE pace_scene pace_render pace_anim CLI11::CLI11 fmt::fmt
  OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json TBB::tbb pace_warnings)
