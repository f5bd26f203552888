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
  src/file_watcher.cpp
  src/gif_command.cpp
  src/live_session.cpp
  src/movie_command.cpp
  src/movie_encoder.cpp
  src/node_speed.cpp
  src/plot_canvas.cpp
  src/plot_sequence.cpp
  src/plot_speed.cpp
  src/process.cpp
  src/progress.cpp
  src/render_command.cpp
  src/render_options.cpp
  src/retime_command.cpp
  src/review_command.cpp
  src/review_folder.cpp
  src/review_page.cpp
  src/scene_path.cpp
  src/serve_command.cpp
  src/sheet_command.cpp
  src/slurm_queue.cpp
  src/speed_command.cpp
  src/speed_report.cpp
  src/speed_samples.cpp
  src/strobe_image.cpp
  src/trajectory_length.cpp
)
target_include_directories(pace_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(pace_cli PRIVATE PACE_VERSION="${PROJECT_VERSION}")
# Public: the headers expose CLI11 (command.h), nlohmann_json (speed_report.h), OpenImageIO's
# ImageBuf (plot_canvas.h) and the renderer's types.
target_link_libraries(pace_cli
  PUBLIC pace_export pace_sequence pace_scene pace_trace pace_image pace_anim CLI11::CLI11 nlohmann_json::nlohmann_json
         OpenImageIO::OpenImageIO
  PRIVATE fmt::fmt pace_warnings)

# The review page's own HTML, CSS and script (review/), built into the library as byte arrays.
set(review_page_files index.html review.css review.js)
list(TRANSFORM review_page_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/review/ OUTPUT_VARIABLE review_page_paths)
string(REPLACE ";" "," review_page_names "${review_page_files}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/review_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/review_assets.cpp -DHEADER=pace/review/review_assets.h
          -DFUNCTION=pace::cli::review_asset -DDIRECTORY=${CMAKE_CURRENT_SOURCE_DIR}/review
          -DNAMES=${review_page_names} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  DEPENDS ${review_page_paths} ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding the review page (tools/review/page/)"
  VERBATIM)
target_sources(pace_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/review_assets.cpp)

# pace serve: cpp-httplib; pace movie: libavcodec, libavformat, libswscale (Debian's, via pkg-config).
find_package(PkgConfig REQUIRED)
pkg_check_modules(httplib REQUIRED IMPORTED_TARGET cpp-httplib)
pkg_check_modules(libav REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
target_link_libraries(pace_cli PRIVATE PkgConfig::httplib PkgConfig::libav)
