# One Catch2 main for every test executable.
add_library(pace_catch_main OBJECT catch_main.cpp)
target_link_libraries(pace_catch_main PUBLIC Catch2::Catch2)

add_subdirectory(anim)
add_subdirectory(renderer)
add_subdirectory(tools)
add_subdirectory(golden)
