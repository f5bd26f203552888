# pace_add_library(NAME SOURCES src/a.cpp ... [PUBLIC dep ...] [PRIVATE dep ...]): one of pace's
# libraries, as every part declares it — a static library of its own sources, its public headers in
# include/pace/<part>/ beside them, pace's warnings, and nothing else implied.
function(pace_add_library name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;PUBLIC;PRIVATE")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "pace_add_library(${name}): unexpected ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} pace_warnings)
endfunction()
