# pace_base: what every library at a boundary shares — InputError (bad input, exit 2), files written
# whole or not at all, the "did you mean" match, and the checks of a JSON text that the glTF and the
# scene reader both make (nesting depth, where a parse failed, line:column). Only nlohmann_json's
# type appears in its headers.
add_library(pace_base STATIC
  src/atomic_file.cpp
  src/closest_match.cpp
  src/json_text.cpp
)
target_include_directories(pace_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_base
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt pace_warnings)
