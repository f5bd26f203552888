# Test executables for renderer/ (each block owned by one part of the work).

# renderer_tests: the Embree ray tracer, image files, frame patterns and frame lists.
add_executable(renderer_tests
  test_camera.cpp
  test_embree_device.cpp
  test_frame_list.cpp
  test_frame_pattern.cpp
  test_image_output.cpp
  test_mesh_loader.cpp
  test_render_determinism.cpp
  test_render_frames.cpp
  test_render_geometry.cpp
  test_render_lighting.cpp
  test_render_motion_blur.cpp
)
target_link_libraries(renderer_tests PRIVATE pace_render pace_catch_main OpenImageIO::OpenImageIO pace_warnings)
catch_discover_tests(renderer_tests)

# scene_tests: scene files read, evaluated at frames, and rendered end to end.
add_executable(scene_tests
  test_scene_loader.cpp
  test_scene_evaluation.cpp
  test_scene_render.cpp
)
target_compile_definitions(scene_tests PRIVATE PACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(scene_tests PRIVATE pace_scene pace_render pace_anim pace_catch_main pace_warnings)
catch_discover_tests(scene_tests TEST_PREFIX "scene: ")
