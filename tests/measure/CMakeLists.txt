# measure_tests: pace_measure in process — speed samples of scene paths and glTF nodes against
# closed forms and the test's own quadrature; speed from Cryptomatte frames the test writes, and
# the one reader of a Cryptomatte layer's layout on headers it writes.
# Compiled alone in the sanitizer pass's unity build: its helpers' short names (frames_between) are also
# another file's.
set_source_files_properties(test_speed_samples.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_executable(measure_tests test_asset_speed.cpp test_cryptomatte_layer.cpp test_frame_matte_speed.cpp test_retime_figures.cpp
                             test_speed_samples.cpp test_still_objects.cpp)
target_compile_definitions(measure_tests PRIVATE PACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# OpenImageIO writes the Cryptomatte frames test_frame_matte_speed.cpp reads back.
target_link_libraries(measure_tests PRIVATE pace_measure pace_sequence pace_gltf pace_test_support
                                            OpenImageIO::OpenImageIO fmt::fmt)
pace_test_cases(measure_tests TEST_PREFIX "speed: ")
