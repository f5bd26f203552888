# gltf_tests: pace_gltf — glTF files built by the tests (tests/support/gltf_builder.h) read back:
# accessors, meshes, materials, nodes, cameras, lights, skins, animations, and bad input.
# Compiled alone in the sanitizer pass's unity build: its helpers' short names (pi) are also another file's.
set_source_files_properties(test_gltf_texture_transform.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_executable(gltf_tests
  test_gltf_accessors.cpp
  test_gltf_content.cpp
  test_gltf_errors.cpp
  test_gltf_texture_transform.cpp
  test_image_format.cpp
)
target_include_directories(gltf_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gltf_tests PRIVATE pace_gltf pace_trace pace_test_support nlohmann_json::nlohmann_json)
pace_test_cases(gltf_tests TEST_PREFIX "gltf: ")
