cmake_minimum_required(VERSION 3.25)
project(pace VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PACE_WERROR "Treat warnings as errors (on in CI)" OFF)
option(PACE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(PACE_BUILD_RENDERER "Build the renderer and the command line (OFF: anim alone, needing only glm)" ON)
option(PACE_BUILD_TESTS "Build the test suite" ON)
option(PACE_END_TO_END_TESTS "Also the tests that run the pace executable and other programs (off: in-process tests only)" ON)
option(PACE_TEST_EACH_CASE "One ctest test per Catch2 test case (off: one per test executable)" ON)
option(PACE_UNITY_TESTS "Compile the test executables as unity builds too (the sanitizer pass)" OFF)
option(PACE_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(PACE_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(PACE_BUILD_PYTHON "Build the Python module `import pace` (python/; needs pybind11-dev, python3-dev)" ON)
if(PACE_BUILD_RENDERER)
  # The Python module and the tool commands' module (pace_tools.so) are shared objects that link
  # pace's static libraries: their code must be PIC.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

include(GNUInstallDirs)
include(cmake/Warnings.cmake)
# PACE_VERSION: the version above as a string ("0.1.0") for whatever prints or records it (`pace
# --version`, the generator of exported glTF files). Defined here only: link pace_version.
add_library(pace_version INTERFACE)
target_compile_definitions(pace_version INTERFACE PACE_VERSION="${PROJECT_VERSION}")
include(cmake/Dependencies.cmake)
include(cmake/PaceLibrary.cmake)
if(PACE_BUILD_FUZZERS)
  # Every pace library instrumented for libFuzzer's coverage, AddressSanitizer and UBSan.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(anim)
# The pace package: `cmake --install` puts anim (pace::anim, its headers) where another project's
# find_package(pace) finds it, beside the pace executable and its scenes (tools/CMakeLists.txt).
# 0.x: a new minor version may change anim's interface, so only the same minor version is taken.
include(CMakePackageConfigHelpers)
set(PACE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/pace)
install(EXPORT paceTargets NAMESPACE pace:: DESTINATION ${PACE_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/paceConfig.cmake.in ${PROJECT_BINARY_DIR}/paceConfig.cmake
                              INSTALL_DESTINATION ${PACE_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/paceConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/paceConfig.cmake ${PROJECT_BINARY_DIR}/paceConfigVersion.cmake
        DESTINATION ${PACE_INSTALL_CMAKEDIR})
if(PACE_BUILD_RENDERER)
  add_subdirectory(renderer)
  add_subdirectory(tools)
  # The loaders and the exporter reach no Embree (nor the tracer that wraps it).
  include(cmake/LayerCheck.cmake)
  foreach(library pace_base pace_image pace_world pace_gltf pace_scene pace_export pace_measure)
    pace_check_does_not_reach(${library} pace_trace embree)
  endforeach()
  if(PACE_BUILD_PYTHON)
    add_subdirectory(python)
    add_subdirectory(blender)  # the add-on's zip carries the module
  endif()
endif()
if(PACE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PACE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(PACE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
