# pace_base: what every library at a boundary shares — InputError (bad input, exit 2), files written
# whole or not at all, the "did you mean" match. No third-party type in its headers.
add_library(pace_base STATIC
  src/atomic_file.cpp
  src/closest_match.cpp
)
target_include_directories(pace_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_base
  PRIVATE fmt::fmt pace_warnings)
