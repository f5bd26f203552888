# pace_sequence: the one sequence pipeline (evaluate, trace, encode on a writer thread, atomic
# write), the checks of where its frames go, and the render request every command that renders
# frames fills (render_request.h: the scene loaded, every value checked, before the first frame).
pace_add_library(pace_sequence
  SOURCES src/frame_render.cpp src/frame_source.cpp src/frame_writer.cpp src/output_files.cpp src/render_request.cpp
          src/scene_path.cpp src/sequence_render.cpp src/shading_mode.cpp src/still_objects.cpp
  PUBLIC pace_scene pace_trace pace_image
  PRIVATE fmt::fmt Threads::Threads TBB::tbb)
