# pace_base: what every library at a boundary shares — InputError (bad input, exit 2), files written
# whole or not at all, the "did you mean" match, and the checks of a JSON text that the glTF and the
# scene reader both make (nesting depth, where a parse failed, line:column), and the running
# executable's path. Only nlohmann_json's
# type appears in its headers.
pace_add_library(pace_base
  SOURCES src/atomic_file.cpp src/closest_match.cpp src/json_text.cpp src/running_executable.cpp
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)
