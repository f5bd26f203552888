# cli_tests: the command-line library pace_cli in process — `pace compare` (cross-checked against
# OpenImageIO's idiff), `pace speed`, `pace sheet` and `pace gif` against closed forms, the test's own
# quadrature and rendered frames. The shell tests below run the `pace` executable end to end.
find_program(PACE_IDIFF_EXECUTABLE idiff REQUIRED)
add_executable(cli_tests
  test_command_line.cpp
  test_compare_command.cpp
  test_compare_images.cpp
  test_compare_sequence.cpp
  test_farm_chunks.cpp
  test_farm_job.cpp
  test_farm_status.cpp
  test_slurm_queue.cpp
  test_speed_pictures.cpp
  test_speed_samples.cpp
)
target_compile_definitions(cli_tests PRIVATE PACE_IDIFF="${PACE_IDIFF_EXECUTABLE}"
  PACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(cli_tests PRIVATE pace_cli pace_test_support fmt::fmt)
catch_discover_tests(cli_tests TEST_SPEC "[compare]" TEST_PREFIX "compare:")
catch_discover_tests(cli_tests TEST_SPEC "[farm]" TEST_PREFIX "farm:")
catch_discover_tests(cli_tests TEST_SPEC "~[compare]~[farm]" TEST_PREFIX "speed:")

# The `pace` binary end to end: idiff's exit codes on oiiotool-made pairs, and sequences.
add_test(NAME "compare: cli" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_cli_test.sh $<TARGET_FILE:pace>)

# The bad-input catalogue (tests/bad_input/catalogue.txt): every malformed or hostile input fails
# with exit code 2, one line naming the file and the place, and no frame written.
add_test(NAME "cli: bad input catalogue"
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/bad_input/run_catalogue.sh $<TARGET_FILE:pace>)

# `pace render` end to end: formats, determinism, --skip-existing, the default scene.
add_test(NAME "cli: render"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_cli_test.sh $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})

# `pace speed`, `sheet` and `gif` end to end: JSON shape, exit codes, pictures, sheet and GIF.
add_test(NAME "speed: cli" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/speed_cli_test.sh $<TARGET_FILE:pace>
  ${PROJECT_SOURCE_DIR})

# `pace farm` on a real one-node Slurm cluster (tools/slurm_local.sh under a root of this build
# tree's own, so several build trees and people can run clusters side by side). The fixture starts it
# unless it runs already and stops only what it started; the tests skip (77) without slurm-wlm.
string(MD5 build_hash "${PROJECT_BINARY_DIR}")
string(SUBSTRING "${build_hash}" 0 10 build_hash)
set(PACE_TEST_SLURM_ROOT /tmp/pace-slurm-${build_hash})
add_test(NAME "farm: start slurm" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_fixture.sh start
  ${PROJECT_SOURCE_DIR} ${PACE_TEST_SLURM_ROOT})
add_test(NAME "farm: stop slurm" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_fixture.sh stop
  ${PROJECT_SOURCE_DIR} ${PACE_TEST_SLURM_ROOT})
set_tests_properties("farm: start slurm" PROPERTIES FIXTURES_SETUP slurm SKIP_RETURN_CODE 77)
set_tests_properties("farm: stop slurm" PROPERTIES FIXTURES_CLEANUP slurm)
add_test(NAME "farm: cli" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm_cli_test.sh $<TARGET_FILE:pace>
  ${PROJECT_SOURCE_DIR} ${PACE_TEST_SLURM_ROOT})
set_tests_properties("farm: cli" PROPERTIES FIXTURES_REQUIRED slurm SKIP_RETURN_CODE 77 TIMEOUT 900)
