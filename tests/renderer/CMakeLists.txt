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
