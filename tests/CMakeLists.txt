# One Catch2 main for every test executable, and the headers the tests share (tests/support/).
add_library(pace_catch_main STATIC catch_main.cpp)
target_link_libraries(pace_catch_main PUBLIC Catch2::Catch2)
add_library(pace_test_support INTERFACE)
target_include_directories(pace_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(pace_test_support INTERFACE pace_catch_main pace_warnings)

# npm packages for the JavaScript references (tests/js/: three.js, glTF-Transform, the Khronos glTF
# Validator, playwright-core). A test that runs Node adds FIXTURES_REQUIRED js.
add_test(NAME "setup: npm ci" COMMAND bash ${PROJECT_SOURCE_DIR}/tools/js_setup.sh)
set_tests_properties("setup: npm ci" PROPERTIES FIXTURES_SETUP js)

# One test executable per library, in the order the libraries build on each other.
add_subdirectory(anim)
if(PACE_BUILD_RENDERER)
  add_subdirectory(image)
  add_subdirectory(trace)
  add_subdirectory(scene)
  add_subdirectory(cli)
  add_subdirectory(export)
  add_subdirectory(golden)
endif()
