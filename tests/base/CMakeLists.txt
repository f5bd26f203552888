# base_tests: pace_base — atomic files, the "did you mean" match, the JSON text checks.
add_executable(base_tests
  test_atomic_file.cpp
  test_closest_match.cpp
  test_json_text.cpp
)
target_link_libraries(base_tests PRIVATE pace_base pace_test_support)
pace_test_cases(base_tests)
