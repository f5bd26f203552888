# pace_review: the review page (`pace review`, `pace serve`) — what it shows as JSON, the
# self-contained index.html, the folder it is written to, its speed panel (graph data and strobe),
# and the live session that renders a scene again whenever its files change (inotify).
pace_add_library(pace_review
  SOURCES src/asset_retime.cpp src/edit_guard.cpp src/file_watcher.cpp src/live_session.cpp src/pass_previews.cpp
          src/review_folder.cpp src/review_page.cpp
          src/speed_panel.cpp src/timing_editor.cpp src/timing_knots.cpp
  # Public: the page holds compare reports and nlohmann_json speed data; the session a prepared render.
  PUBLIC pace_compare pace_measure pace_sequence pace_image nlohmann_json::nlohmann_json
  PRIVATE pace_export pace_pictures OpenImageIO::OpenImageIO fmt::fmt ZLIB::ZLIB)

# The page's own HTML, CSS and script (page/), built into the library as byte arrays.
set(review_page_files index.html review.css review.js speed_panel.js timing_panel.js pass_picker.js)
list(TRANSFORM review_page_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/page/ OUTPUT_VARIABLE review_page_paths)
string(REPLACE ";" "," review_page_names "${review_page_files}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/review_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/review_assets.cpp -DHEADER=pace/review/review_assets.h
          -DFUNCTION=pace::review::review_asset -DDIRECTORY=${CMAKE_CURRENT_SOURCE_DIR}/page
          -DNAMES=${review_page_names} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  DEPENDS ${review_page_paths} ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding the review page (tools/review/page/)"
  VERBATIM)
target_sources(pace_review PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/review_assets.cpp)
