# sequence_tests: pace_sequence — the sequence pipeline over render threads, cancellation, the
# frame writer (atomic writes, errors) and skip_existing. Frames are read back with OpenImageIO
# itself and compared with the pixels of a scene known by hand (sequence_test_scene.h).
add_executable(sequence_tests
  test_frame_writer.cpp
  test_sequence_cancel.cpp
  test_sequence_skip_existing.cpp
  test_sequence_threads.cpp
  test_still_objects.cpp
)
target_link_libraries(sequence_tests PRIVATE pace_sequence pace_test_support OpenImageIO::OpenImageIO)
pace_test_cases(sequence_tests TEST_PREFIX "sequence: ")
