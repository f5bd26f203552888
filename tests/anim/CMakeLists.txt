# Test executables for anim/ (each block owned by one part of the work).

# Arc length, timing curves, distance timing, position motion.
add_executable(anim_timing_tests
  test_arc_length.cpp
  test_timing.cpp
  test_distance_timing.cpp
  test_position_motion.cpp
)
target_link_libraries(anim_timing_tests PRIVATE pace_anim pace_catch_main pace_warnings)
catch_discover_tests(anim_timing_tests)

# Curves, slopes, editing, B-splines, paths, channels.
add_executable(anim_curve_tests
  test_hermite.cpp
  test_curve.cpp
  test_slopes.cpp
  test_editing.cpp
  test_bspline.cpp
  test_path.cpp
  test_channels.cpp
)
target_link_libraries(anim_curve_tests PRIVATE pace_anim pace_catch_main pace_warnings)
catch_discover_tests(anim_curve_tests)
