# world_tests: pace_world — the camera's rays and projection, the look-at basis. Builds without Embree.
add_executable(world_tests
  test_camera.cpp
  test_look_at.cpp
)
target_link_libraries(world_tests PRIVATE pace_world pace_test_support)
pace_test_cases(world_tests)
