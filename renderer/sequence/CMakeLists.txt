# pace_sequence: the one sequence pipeline (evaluate, trace, encode on a writer thread, atomic
# write), the checks of where its frames go, and the render request every command that renders
# frames fills (render_request.h: the scene loaded, every value checked, before the first frame).
add_library(pace_sequence STATIC
  src/frame_writer.cpp
  src/output_files.cpp
  src/render_request.cpp
  src/scene_path.cpp
  src/sequence_render.cpp
)
target_include_directories(pace_sequence PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_sequence
  PUBLIC pace_scene pace_trace pace_image
  PRIVATE fmt::fmt Threads::Threads TBB::tbb pace_warnings)
