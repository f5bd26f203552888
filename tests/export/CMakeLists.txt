# export_tests: pace_export — scenes written as glTF, read back with tinygltf's parser and checked
# against pace's own motion by the glTF specification's own formulas (gltf_reading.h). The
# command-line tests run the Khronos glTF Validator on every shipped scene's export.
add_executable(export_tests
  test_gltf_motion.cpp
  test_gltf_structure.cpp
)
target_compile_definitions(export_tests PRIVATE PACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(export_tests PRIVATE pace_export pace_scene TinyGLTF::TinyGLTF fmt::fmt pace_test_support)
catch_discover_tests(export_tests TEST_PREFIX "export: ")

# Every shipped scene exported (.glb, and the preview as .gltf too) passes the Khronos glTF
# Validator with no errors.
add_test(NAME "export: glTF validator over scenes/"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate_exports.sh $<TARGET_FILE:pace> ${PROJECT_SOURCE_DIR})
set_tests_properties("export: glTF validator over scenes/" PROPERTIES FIXTURES_REQUIRED js)
