# pace_image: rendered images in memory and as files. OpenImageIO stays behind this library's
# sources; its headers expose only glm and the standard library.
add_library(pace_image STATIC
  src/frame_list.cpp
  src/frame_pattern.cpp
  src/frame_rate.cpp
  src/image.cpp
  src/image_output.cpp
  src/sequence_pattern.cpp
  src/srgb.cpp
)
target_include_directories(pace_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_image
  PUBLIC pace_base glm::glm
  PRIVATE OpenImageIO::OpenImageIO fmt::fmt pace_warnings)
