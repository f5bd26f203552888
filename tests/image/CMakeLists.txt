# image_tests: pace_image — frame lists and patterns, sequences on disk, image files, the sRGB encoding.
add_executable(image_tests
  test_frame_list.cpp
  test_frame_file_check.cpp
  test_frame_pattern.cpp
  test_cryptomatte.cpp
  test_frame_rate.cpp
  exr_decoded.cpp
  test_exr_chunks.cpp
  test_image_encoding.cpp
  test_image_output.cpp
  test_image_overlay.cpp
  test_sequence_pattern.cpp
  test_pixel_memory.cpp
  test_srgb.cpp
)
target_link_libraries(image_tests PRIVATE pace_image pace_image_input pace_test_support OpenImageIO::OpenImageIO
  OpenEXR::OpenEXR ZLIB::ZLIB)
pace_test_cases(image_tests)
