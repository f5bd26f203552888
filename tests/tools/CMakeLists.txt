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
  ${PROJECT_SOURCE_DIR}/tools/pace/compare_frame_list.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/compare_frame_pattern.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/compare_report.cpp
  ${PROJECT_SOURCE_DIR}/tools/pace/compare_sequence.cpp
)
target_include_directories(compare_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/pace)
target_compile_definitions(compare_tests PRIVATE PACE_IDIFF="${PACE_IDIFF_EXECUTABLE}")
target_link_libraries(compare_tests PRIVATE pace_catch_main OpenImageIO::OpenImageIO CLI11::CLI11 fmt::fmt
  pace_warnings)
catch_discover_tests(compare_tests TEST_PREFIX "compare: ")
