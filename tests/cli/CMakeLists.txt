# cli_tests: the command-line library pace_cli in process — `pace compare` (cross-checked against
# OpenImageIO's idiff), `pace speed`, `pace sheet` and `pace gif` against closed forms, the test's own
# quadrature and rendered frames. The shell tests below run the `pace` executable end to end.
find_program(PACE_IDIFF_EXECUTABLE idiff REQUIRED)
add_executable(cli_tests
  test_command_line.cpp
  test_compare_command.cpp
  test_compare_images.cpp
  test_compare_sequence.cpp
  test_speed_pictures.cpp
  test_speed_samples.cpp
  # The bad-input catalogue (tests/bad_input/catalogue.txt) through run_command_line(), in process:
  # every malformed or hostile input fails with exit code 2, one line naming the file and the
  # place, and no frame written.
  ${PROJECT_SOURCE_DIR}/tests/bad_input/test_catalogue.cpp
)
target_compile_definitions(cli_tests PRIVATE PACE_IDIFF="${PACE_IDIFF_EXECUTABLE}"
  PACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(cli_tests PRIVATE pace_cli pace_test_support fmt::fmt)
# [idiff]: the cross-checks that run /usr/bin/idiff beside pace; label "reference", which the
# sanitizer pass skips (they run the same pace code as the other compare tests, and idiff is slow).
pace_test_cases(cli_tests TEST_SPEC "[compare]~[idiff]" TEST_PREFIX "compare: ")
pace_test_cases(cli_tests TEST_SPEC "[idiff]" TEST_PREFIX "compare: " LABELS reference)
pace_test_cases(cli_tests TEST_SPEC "[bad_input]" TEST_PREFIX "bad input: ")
pace_test_cases(cli_tests TEST_SPEC "[command_line]" TEST_PREFIX "cli: ")
pace_test_cases(cli_tests TEST_SPEC "~[compare]~[bad_input]~[command_line]" TEST_PREFIX "speed: ")

# The `pace` binary end to end: idiff's exit codes on oiiotool-made pairs, and sequences.
pace_add_end_to_end_test("compare: cli" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_cli_test.sh $<TARGET_FILE:pace>)

# `pace render` end to end: formats, determinism, --skip-existing, the default scene.
pace_add_end_to_end_test("cli: render"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_cli_test.sh $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})
# ... onto a full disk (a tmpfs; skipped, and reported so, where it cannot be mounted).
pace_add_end_to_end_test("cli: render onto a full disk"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_full_disk_test.sh $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})

# `pace speed`, `sheet` and `gif` end to end: JSON shape, exit codes, pictures, sheet and GIF.
pace_add_end_to_end_test("speed: cli" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/speed_cli_test.sh $<TARGET_FILE:pace>
  ${PROJECT_SOURCE_DIR})
