# world_tests: pace_world — the camera's rays and projection. Builds without Embree.
add_executable(world_tests
  test_camera.cpp
)
target_link_libraries(world_tests PRIVATE pace_world pace_test_support)
pace_test_cases(world_tests)
