# compare_tests: pace_compare in process, cross-checked against OpenImageIO's idiff.
find_program(PACE_IDIFF_EXECUTABLE idiff REQUIRED)
# Compiled alone in the sanitizer pass's unity build: their helpers' short names are also another file's.
set_source_files_properties(test_compare_images.cpp test_compare_sequence.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_executable(compare_tests test_compare_images.cpp test_compare_sequence.cpp)
target_compile_definitions(compare_tests PRIVATE PACE_IDIFF="${PACE_IDIFF_EXECUTABLE}")
target_link_libraries(compare_tests PRIVATE pace_compare pace_test_support OpenImageIO::OpenImageIO fmt::fmt)
# [idiff]: the cross-checks that run /usr/bin/idiff beside pace; label "reference", which the
# sanitizer pass skips (they run the same pace code as the other compare tests, and idiff is slow).
pace_test_cases(compare_tests TEST_SPEC "~[idiff]" TEST_PREFIX "compare: ")
pace_test_cases(compare_tests TEST_SPEC "[idiff]" TEST_PREFIX "compare: " LABELS reference)
