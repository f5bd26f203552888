# Test executables for tools/ (each block owned by one part of the work).

# compare: `pace compare` (tools/pace/compare*.cpp), built here from its sources so that it is
# tested without the whole `pace` executable; cross-checked against OpenImageIO's idiff.
find_program(PACE_IDIFF_EXECUTABLE idiff REQUIRED)
add_executable(compare_tests
  test_compare_frame_pattern.cpp
  test_compare_images.cpp
  test_compare_sequence.cpp
  test_compare_command.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/compare.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/compare_command.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/compare_frame_pattern.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/compare_report.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/compare_sequence.cpp
)
target_include_directories(compare_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/pace)
target_compile_definitions(compare_tests PRIVATE PACE_IDIFF="${PACE_IDIFF_EXECUTABLE}")
# pace_render for its frame patterns and frame lists, which compare shares with `pace render`.
target_link_libraries(compare_tests PRIVATE pace_catch_main pace_render OpenImageIO::OpenImageIO CLI11::CLI11
  fmt::fmt pace_warnings)
catch_discover_tests(compare_tests TEST_PREFIX "compare:")
# The `pace` binary end to end: idiff's exit codes on oiiotool-made pairs, and sequences.
add_test(NAME "compare: cli" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_cli_test.sh $<TARGET_FILE:pace>)

# The bad-input catalogue (tests/bad_input/catalogue.txt): every malformed or hostile input fails
# with exit code 2, one line naming the file and the place, and no frame written.
add_test(NAME "cli: bad input catalogue"
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/bad_input/run_catalogue.sh $<TARGET_FILE:pace>)

# `pace render` end to end: formats, determinism, --skip-existing, the default scene.
add_test(NAME "cli: render"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_cli_test.sh $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})

# speed: `pace speed`, `pace sheet`, `pace gif` (tools/pace/speed_*, plot_*, strobe_*, sheet/gif
# commands), built here from their sources and tested in process against closed forms, the test's
# own quadrature and rendered frames.
add_executable(speed_tests
  test_speed_samples.cpp
  test_speed_pictures.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/compare_frame_pattern.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/gif_command.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/output_check.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/plot_canvas.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/plot_sequence.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/plot_speed.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/scene_path.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/sheet_command.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/speed_command.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/speed_report.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/speed_samples.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/strobe_image.cpp
)
target_include_directories(speed_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/pace)
target_compile_definitions(speed_tests PRIVATE PACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PACE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
target_link_libraries(speed_tests PRIVATE pace_catch_main pace_scene pace_render pace_anim OpenImageIO::OpenImageIO
  CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json TBB::tbb pace_warnings)
catch_discover_tests(speed_tests TEST_PREFIX "speed:")
# The `pace` binary end to end: JSON shape, exit codes, pictures, sheet and GIF from a render.
add_test(NAME "speed: cli" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/speed_cli_test.sh $<TARGET_FILE:pace>
  ${PROJECT_SOURCE_DIR})
