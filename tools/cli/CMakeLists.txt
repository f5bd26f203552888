# pace_cli: every `pace` subcommand, one file each, as a library that the `pace` executable and the
# command-line tests link (each source compiled once).
add_library(pace_cli STATIC
  src/animated_gif.cpp
  src/app.cpp
  src/compare.cpp
  src/compare_command.cpp
  src/compare_report.cpp
  src/compare_sequence.cpp
  src/export_command.cpp
  src/contact_sheet.cpp
  src/farm_chunks.cpp
  src/farm_command.cpp
  src/farm_job.cpp
  src/farm_queue.cpp
  src/farm_status.cpp
  src/farm_submit.cpp
  src/gif_command.cpp
  src/plot_canvas.cpp
  src/plot_sequence.cpp
  src/plot_speed.cpp
  src/process.cpp
  src/progress.cpp
  src/render_command.cpp
  src/render_options.cpp
  src/scene_path.cpp
  src/sheet_command.cpp
  src/slurm_queue.cpp
  src/speed_command.cpp
  src/speed_report.cpp
  src/speed_samples.cpp
  src/strobe_image.cpp
)
target_include_directories(pace_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(pace_cli PRIVATE PACE_VERSION="${PROJECT_VERSION}")
# Public: the headers expose CLI11 (command.h), nlohmann_json (speed_report.h), OpenImageIO's
# ImageBuf (plot_canvas.h) and the renderer's types.
target_link_libraries(pace_cli
  PUBLIC pace_export pace_sequence pace_scene pace_trace pace_image pace_anim CLI11::CLI11 nlohmann_json::nlohmann_json
         OpenImageIO::OpenImageIO
  PRIVATE fmt::fmt pace_warnings)
