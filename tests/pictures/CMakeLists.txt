# pictures_tests: pace_pictures — the speed plot, strobe, contact sheet and GIF against closed
# forms and rendered frames, and `pace speed --plot`, `sheet` and `gif` through the command line.
add_executable(pictures_tests test_speed_pictures.cpp)
target_compile_definitions(pictures_tests PRIVATE PACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(pictures_tests PRIVATE pace_pictures pace_cli pace_sequence pace_test_support fmt::fmt)
pace_test_cases(pictures_tests TEST_PREFIX "speed: ")
