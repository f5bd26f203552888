# renderer: scene files (pace_scene) and the Embree ray tracer with OpenImageIO output (pace_render).
# anim knows nothing of either; both use anim.

# The ray tracer, images and image files: Embree, TBB and OpenImageIO live here only.
add_library(pace_render STATIC)
set(pace_render_sources
  src/camera.cpp
  src/embree_device.cpp
  src/frame_list.cpp
  src/frame_pattern.cpp
  src/image.cpp
  src/image_output.cpp
  src/instance_layer.cpp
  src/mesh_loader.cpp
  src/prototype_scene.cpp
  src/renderer.cpp
  src/shapes.cpp
  src/tile_tracer.cpp
)
target_sources(pace_render PRIVATE ${pace_render_sources})
target_include_directories(pace_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_render
  PUBLIC glm::glm fmt::fmt
  PRIVATE embree TBB::tbb OpenImageIO::OpenImageIO tinyobjloader::tinyobjloader Threads::Threads pace_warnings)

# Scene files: JSON to anim motions and geometry, and a scene evaluated at a frame.
add_library(pace_scene STATIC)
set(pace_scene_sources
  src/scene_error.cpp
  src/json_locations.cpp
  src/json_reader.cpp
  src/channel_reader.cpp
  src/motion_reader.cpp
  src/scene_loader.cpp
  src/scene_evaluator.cpp
)
target_sources(pace_scene PRIVATE ${pace_scene_sources})
target_include_directories(pace_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_scene
  PUBLIC pace_anim pace_render glm::glm
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt tinyobjloader::tinyobjloader pace_warnings)
