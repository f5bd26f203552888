# The sanitizer pass builds the tests as a unity build too (PACE_UNITY_TESTS): Catch2's header is
# most of a test file's compile time. The files whose anonymous-namespace helpers share a short name
# with another file's (width, check_near, pi, ...) are left out of it in their folders
# (SKIP_UNITY_BUILD_INCLUSION); the Release build compiles every test file alone.
set(CMAKE_UNITY_BUILD ${PACE_UNITY_TESTS})

# pace_test_cases(TARGET [TEST_SPEC spec] [TEST_PREFIX prefix] [LABELS labels]): TARGET's Catch2
# test cases (those matching the spec) as ctest tests — one per test case with PACE_TEST_EACH_CASE,
# or else one running them all, for the sanitizer pass, where starting an instrumented executable
# costs seconds each time. Catch2 runs with `-w NoTests`: a filter that matches no test case fails
# (exit code 2) instead of passing with nothing run. Discovery makes no test at all of a spec that
# matches nothing, so one test more lists the spec's test cases and fails when there are none
# (Catch2 2 exits with the number listed, hence the pass expression instead of the exit code).
function(pace_test_cases target)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "TEST_SPEC;TEST_PREFIX;LABELS" "")
  if(PACE_TEST_EACH_CASE)
    set(listed "${ARG_TEST_PREFIX}${target} has test cases")
    if(ARG_TEST_SPEC)
      set(listed "${ARG_TEST_PREFIX}${target} has test cases matching ${ARG_TEST_SPEC}")
    endif()
    add_test(NAME "${listed}" COMMAND ${target} ${ARG_TEST_SPEC} --list-test-names-only)
    set_tests_properties("${listed}" PROPERTIES PASS_REGULAR_EXPRESSION "[^ \t\r\n]")
    set(options EXTRA_ARGS -w NoTests)
    if(ARG_TEST_SPEC)
      list(APPEND options TEST_SPEC "${ARG_TEST_SPEC}")
    endif()
    if(ARG_TEST_PREFIX)
      list(APPEND options TEST_PREFIX "${ARG_TEST_PREFIX}")
    endif()
    if(ARG_LABELS)
      list(APPEND options PROPERTIES LABELS "${ARG_LABELS}")
    endif()
    catch_discover_tests(${target} ${options})
  else()
    set(name "${target}")
    if(ARG_TEST_SPEC)
      set(name "${target} ${ARG_TEST_SPEC}")
    endif()
    add_test(NAME "${name}" COMMAND ${target} ${ARG_TEST_SPEC} -w NoTests)
    if(ARG_LABELS)
      set_tests_properties("${name}" PROPERTIES LABELS "${ARG_LABELS}")
    endif()
  endif()
endfunction()

# One Catch2 main for every test executable, and the headers the tests share (tests/support/).
add_library(pace_catch_main STATIC catch_main.cpp)
target_link_libraries(pace_catch_main PUBLIC Catch2::Catch2)
add_library(pace_test_support INTERFACE)
target_include_directories(pace_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(pace_test_support INTERFACE pace_catch_main pace_warnings)

# pace_add_end_to_end_test(NAME COMMAND ...): a test that runs the `pace` executable (or another
# program on its output) end to end. Such tests are slow and reach no code of pace's that the
# in-process tests do not, so the sanitizer pass leaves them out (PACE_END_TO_END_TESTS=OFF, see
# scripts/test.sh). Label end_to_end; exit code 77 tells ctest the test was skipped, and why.
function(pace_add_end_to_end_test name)
  if(PACE_END_TO_END_TESTS)
    add_test(NAME "${name}" ${ARGN})
    set_tests_properties("${name}" PROPERTIES LABELS end_to_end SKIP_RETURN_CODE 77)
  endif()
endfunction()

# scripts/test.sh's skip check (tests/check_skips.py against tests/allowed_skips.txt) fails on a skip
# that is not allowed, on a ctest run of its own.
add_test(NAME "tests: the CI skip check fails on a skip not allowed"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_skips_selftest.sh ${PROJECT_SOURCE_DIR})

# npm packages for the JavaScript references (tests/js/: three.js, glTF-Transform, the Khronos glTF
# Validator, playwright-core, puppeteer-core). A test that runs Node adds FIXTURES_REQUIRED js; all
# of them are end-to-end tests, so a build without those (the sanitizer pass's) skips npm ci.
if(PACE_END_TO_END_TESTS)
  add_test(NAME "setup: npm ci" COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/js_setup.sh)
  set_tests_properties("setup: npm ci" PROPERTIES FIXTURES_SETUP js)
endif()

# One test executable per library, in the order the libraries build on each other.
add_subdirectory(anim)
add_subdirectory(install)
if(PACE_BUILD_RENDERER)
  add_subdirectory(base)
  add_subdirectory(image)
  add_subdirectory(world)
  add_subdirectory(trace)
  add_subdirectory(gltf_loader)
  add_subdirectory(scene)
  add_subdirectory(sequence)
  add_subdirectory(measure)
  add_subdirectory(compare)
  add_subdirectory(pictures)
  add_subdirectory(review)
  add_subdirectory(farm)
  add_subdirectory(cli)
  add_subdirectory(export)
  add_subdirectory(golden)
  add_subdirectory(gltf)
endif()
