# trace_tests: pace_trace — the Embree device, ray packets, sample patterns, and rendered
# pixels (geometry, lighting, alpha, motion blur, determinism, frames).
# Compiled alone in the sanitizer pass's unity build: their helpers' short names are also another file's.
set_source_files_properties(test_render_aovs.cpp test_render_material_mattes.cpp test_render_geometry.cpp test_render_lighting.cpp test_render_motion_blur.cpp test_render_punctual_lights.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_executable(trace_tests
  test_embree_device.cpp
  test_pixel_projection.cpp
  test_render_deforming.cpp
  test_render_direct.cpp
  test_ray_packets.cpp
  test_render_alpha.cpp
  test_render_background.cpp
  test_render_aovs.cpp
  test_render_determinism.cpp
  test_render_flat_colors.cpp
  test_render_frames.cpp
  test_render_geometry.cpp
  test_render_lighting.cpp
  test_render_material_mattes.cpp
  test_render_materials.cpp
  test_render_motion_blur.cpp
  test_render_punctual_lights.cpp
  test_render_still.cpp
  test_sample_pattern.cpp
)
# test_embree_device.cpp, test_pixel_projection.cpp, test_ray_packets.cpp, test_sample_pattern.cpp and the normals case of
# test_render_geometry.cpp test the library's internals (trace/src/).
target_include_directories(trace_tests PRIVATE ${PROJECT_SOURCE_DIR}/renderer/trace/src)
target_link_libraries(trace_tests PRIVATE pace_trace pace_test_support embree)
pace_test_cases(trace_tests)
