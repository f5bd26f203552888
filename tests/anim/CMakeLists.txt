# anim_tests: the motion-curve library alone (curves, slopes, editing, B-splines, paths, channels,
# arc length, timing). Needs nothing but anim, glm and Catch2.
# Compiled alone in the sanitizer pass's unity build: their helpers' short names are also another file's.
set_source_files_properties(test_rotation_rate.cpp test_time_warp.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_executable(anim_tests
  test_arc_length.cpp
  test_bspline.cpp
  test_channels.cpp
  test_curve.cpp
  test_distance_timing.cpp
  test_editing.cpp
  test_hermite.cpp
  test_one_sided_rates.cpp
  test_path.cpp
  test_position_motion.cpp
  test_quaternion_curve.cpp
  test_rotation_rate.cpp
  test_slopes.cpp
  test_time_warp.cpp
  test_timing.cpp
)
target_link_libraries(anim_tests PRIVATE pace_anim pace_test_support)
pace_test_cases(anim_tests)
