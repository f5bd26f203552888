# libFuzzer targets (PACE_BUILD_FUZZERS=ON; clang only). tests/fuzz/run_fuzzers.sh configures a
# separate build with them, seeds the corpora and runs each for a bounded time.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PACE_BUILD_FUZZERS needs clang++ for libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# The anim constructors, editors and evaluators on hostile numbers.
add_executable(fuzz_curves fuzz_curves.cpp)
target_link_libraries(fuzz_curves PRIVATE pace_anim glm::glm pace_warnings)
target_link_options(fuzz_curves PRIVATE -fsanitize=fuzzer)

# parse_scene on arbitrary bytes, then the scene evaluated at a few frames.
add_executable(fuzz_scene_loader fuzz_scene_loader.cpp)
target_link_libraries(fuzz_scene_loader PRIVATE pace_scene glm::glm nlohmann_json::nlohmann_json pace_warnings)
target_link_options(fuzz_scene_loader PRIVATE -fsanitize=fuzzer)

# parse_gltf on arbitrary bytes (GLB or JSON), the asset made a scene and its frames described.
add_executable(fuzz_gltf_loader fuzz_gltf_loader.cpp)
target_link_libraries(fuzz_gltf_loader PRIVATE pace_scene glm::glm pace_warnings)
target_link_options(fuzz_gltf_loader PRIVATE -fsanitize=fuzzer)

# The loaders' fuzzers, like the loaders, reach no Embree target (nor the tracer that wraps it).
foreach(fuzzer fuzz_scene_loader fuzz_gltf_loader)
  pace_check_does_not_reach(${fuzzer} pace_trace embree)
endforeach()
