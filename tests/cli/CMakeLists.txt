# cli_tests: the command line (pace_cli) in process — `pace compare`'s exit codes (cross-checked
# against OpenImageIO's idiff), the command line itself, and the bad-input catalogue. The shell tests
# below run the `pace` executable end to end.
find_program(PACE_IDIFF_EXECUTABLE idiff REQUIRED)
add_executable(cli_tests
  test_command_line.cpp
  test_compare_command.cpp
  # The bad-input catalogue (tests/bad_input/catalogue.txt) through run_command_line(), in process:
  # every malformed or hostile input fails with exit code 2, one line naming the file and the
  # place, and no frame written.
  ${PROJECT_SOURCE_DIR}/tests/bad_input/test_catalogue.cpp
)
target_compile_definitions(cli_tests PRIVATE PACE_IDIFF="${PACE_IDIFF_EXECUTABLE}"
  PACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(cli_tests PRIVATE pace_cli pace_compare pace_gltf pace_test_support fmt::fmt)
pace_test_cases(cli_tests TEST_SPEC "[compare]~[idiff]" TEST_PREFIX "compare: ")
pace_test_cases(cli_tests TEST_SPEC "[idiff]" TEST_PREFIX "compare: " LABELS reference)
pace_test_cases(cli_tests TEST_SPEC "[bad_input]" TEST_PREFIX "bad input: ")
pace_test_cases(cli_tests TEST_SPEC "[command_line]" TEST_PREFIX "cli: ")

# The `pace` binary end to end: idiff's exit codes on oiiotool-made pairs, and sequences.
pace_add_end_to_end_test("compare: cli" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_cli_test.sh $<TARGET_FILE:pace>)

# `pace render` end to end: formats, determinism, --skip-existing, the default scene.
pace_add_end_to_end_test("cli: render"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_cli_test.sh $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})
# The executable's layout: render loads no OpenImageIO or libav; the other subcommands come from the
# module pace_tools.so and work through `pace` (docs/executables.md).
pace_add_end_to_end_test("cli: executable layout"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/executable_layout_test.sh $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})
# ... onto a full disk (a tmpfs; skipped, and reported so, where it cannot be mounted).
pace_add_end_to_end_test("cli: render onto a full disk"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_full_disk_test.sh $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})

# `pace speed`, `sheet` and `gif` end to end: JSON shape, exit codes, pictures, sheet and GIF.
pace_add_end_to_end_test("speed: cli" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/speed_cli_test.sh $<TARGET_FILE:pace>
  ${PROJECT_SOURCE_DIR})

# `pace speed --from-frames` on pace's frames: the matte's steps against pace speed's projection.
pace_add_end_to_end_test("speed: from frames" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/speed_from_frames_cli_test.sh
  $<TARGET_FILE:pace>)

# glTF assets through `pace render` and `pace speed` end to end (tests/gltf/assets/).
pace_add_end_to_end_test("cli: gltf" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gltf_cli_test.sh $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})

# `pace farm` on a real one-node Slurm cluster (scripts/slurm_local.sh under a root of this build
# tree's own, so several build trees and people can run clusters side by side). The fixture starts it
# unless it runs already and stops only what it started; the tests skip (77) without slurm-wlm.
if(PACE_END_TO_END_TESTS)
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
  set_tests_properties("farm: start slurm" "farm: stop slurm" "farm: cli" PROPERTIES LABELS end_to_end)
endif()

# `pace review` and `pace movie` end to end: the folder and page, --from, golden EXR, bad input;
# the movie checked by ffprobe, ffmpeg's decoding and the script's own PSNR.
pace_add_end_to_end_test("review: cli" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/review_cli_test.sh $<TARGET_FILE:pace>
  ${PROJECT_SOURCE_DIR})
pace_add_end_to_end_test("movie: cli" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/movie_cli_test.sh $<TARGET_FILE:pace>
  ${PROJECT_SOURCE_DIR})

# `pace serve` over real HTTP without a browser: a port in use, /frames/ 404s, the timing editor's
# routes (ETag, If-Match, 400s leaving the file, the Content-Type/Host/Origin guard, a 20-PUT burst).
pace_add_end_to_end_test("serve: cli" COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/serve_cli_test.py
  $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})

# The review page and the live server in Debian's Chromium (playwright-core) and Firefox ESR
# (puppeteer-core over WebDriver BiDi) (tests/js/). Exit code 77: the browser is not installed.
find_program(PACE_NODE_EXECUTABLE node)
if(PACE_NODE_EXECUTABLE)
  foreach(browser_test IN ITEMS "review: page in Chromium|review_page_test.mjs" "serve: live page in Chromium|serve_page_test.mjs"
                                "review: page in Firefox|review_firefox_test.mjs"
                                "serve: live page in Firefox|serve_firefox_test.mjs"
                                "serve: timing editor in Chromium|timing_page_test.mjs"
                                "serve: timing editor in Firefox|timing_firefox_test.mjs"
                                "review: pass picker in Chromium|pass_picker_test.mjs"
                                "review: pass picker in Firefox|pass_picker_firefox_test.mjs")
    string(REPLACE "|" ";" browser_test "${browser_test}")
    list(GET browser_test 0 name)
    list(GET browser_test 1 script)
    pace_add_end_to_end_test("${name}" COMMAND ${PACE_NODE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/js/${script}
      $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})
    if(PACE_END_TO_END_TESTS)
      set_tests_properties("${name}" PROPERTIES FIXTURES_REQUIRED js TIMEOUT 300)
    endif()
  endforeach()
endif()

# `pace render --aov` end to end: channels, the motion pass against `pace speed`, determinism,
# --skip-existing, refusals.
pace_add_end_to_end_test("cli: render passes"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/aov_cli_test.sh $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})

# --shading speed: a ball's colour per frame against a closed form, the rest grey, the legend.
pace_add_end_to_end_test("cli: render --shading speed"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/speed_shading_cli_test.sh $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})

# Blender's compositor picks objects' mattes from a pace EXR with Cryptomatte (skipped, 77,
# without Blender).
pace_add_end_to_end_test("cli: cryptomatte in Blender's compositor"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cryptomatte_blender_test.sh $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})
# ... and pace speed --from-frames measures Blender Cycles' frames (skipped, 77, without Blender).
pace_add_end_to_end_test("speed: from Blender's frames"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/speed_from_frames_blender_test.sh $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})
if(PACE_END_TO_END_TESTS)  # without them (the sanitizer pass) the tests are not declared
  set_tests_properties("cli: cryptomatte in Blender's compositor" "speed: from Blender's frames"
                       PROPERTIES LABELS "end_to_end;reference")
endif()
