# export_tests: pace_export — scenes written as glTF, read back with tinygltf's parser and checked
# against pace's own motion by the glTF specification's own formulas (gltf_reading.h). The
# command-line tests run the Khronos glTF Validator on every shipped scene's export.
add_executable(export_tests
  test_asset_export.cpp
  test_gltf_motion.cpp
  test_gltf_structure.cpp
  test_retime_keys.cpp
)
target_compile_definitions(export_tests PRIVATE PACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(export_tests PRIVATE pace_export pace_scene TinyGLTF::TinyGLTF fmt::fmt pace_test_support)
pace_test_cases(export_tests TEST_PREFIX "export: ")

# `pace export` end to end: output, --quiet, and bad input (exit 2, one line, no partial file).
pace_add_end_to_end_test("export: cli" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export_cli_test.sh $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})

# `pace retime` end to end: what it prints, the validator on its output (.glb and .gltf from each kind
# of input), `pace speed --check-uniform 1e-4` on its own output, what it keeps, and bad input.
pace_add_end_to_end_test("export: retime cli"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/retime_cli_test.sh $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})

# Every shipped scene and every export test scene exported (.glb, and the preview as .gltf too)
# passes the Khronos glTF Validator with no errors.
pace_add_end_to_end_test("export: glTF validator over scenes/"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate_exports.sh $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})

# Export round trip: Blender 3.4 imports scenes/crane.json's export and renders coverage masks
# through its camera (Cycles); IoU with pace's own coverage ≥ 0.97; and the exports of skin.glb and
# morph.gltf against pace's renders of the assets themselves. Skipped without Blender.
pace_add_end_to_end_test("export: Blender round trip"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blender_round_trip.sh $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})

# three.js plays exported scenes as pace moves them (world positions and rotations of every node at
# every frame); pace's side comes from pace_world_motion, which evaluates the scene with pace_scene
# (built only for the end-to-end tests, its only users).
if(PACE_END_TO_END_TESTS)
  add_executable(pace_world_motion pace_world_motion.cpp)
  target_link_libraries(pace_world_motion PRIVATE pace_scene nlohmann_json::nlohmann_json pace_warnings)
endif()
pace_add_end_to_end_test("export: three.js playback"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/three_playback.sh $<TARGET_FILE:pace> $<TARGET_FILE:pace_world_motion>
          ${PROJECT_SOURCE_DIR})
if(PACE_END_TO_END_TESTS)
  set_tests_properties("export: glTF validator over scenes/" "export: three.js playback" "export: retime cli"
    PROPERTIES FIXTURES_REQUIRED js)
endif()
