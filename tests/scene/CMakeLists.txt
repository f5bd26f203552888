# scene_tests: pace_scene — scene files read, OBJ meshes, scenes evaluated at frames and rendered
# end to end (the renders through pace_trace, which pace_scene itself does not link).
# Compiled alone in the sanitizer pass's unity build: their helpers' short names are also another file's.
set_source_files_properties(test_asset_deformation.cpp test_asset_evaluation.cpp test_scene_evaluation.cpp test_scene_render.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_executable(scene_tests
  test_asset_cameras_lights.cpp
  test_asset_deformation.cpp
  test_asset_evaluation.cpp
  test_asset_render.cpp
  test_documented_limits.cpp
  test_mesh_loader.cpp
  test_scene_files.cpp
  test_scene_evaluation.cpp
  test_scene_loader.cpp
  test_scene_render.cpp
)
target_compile_definitions(scene_tests PRIVATE PACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(scene_tests PRIVATE pace_scene pace_trace pace_test_support nlohmann_json::nlohmann_json fmt::fmt)
pace_test_cases(scene_tests TEST_PREFIX "scene: ")
