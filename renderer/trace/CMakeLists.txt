# pace_trace: the Embree 3 ray tracer. Embree and TBB are private: embree_device.h and the tile
# tracer live in src/, and the public headers (renderer, camera, frame description, shapes) need
# only glm and pace_image.
add_library(pace_trace STATIC
  src/camera.cpp
  src/deforming_meshes.cpp
  src/embree_device.cpp
  src/instance_layer.cpp
  src/prototype_scene.cpp
  src/renderer.cpp
  src/shapes.cpp
  src/tile_tracer.cpp
)
target_include_directories(pace_trace PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_trace
  PUBLIC pace_image glm::glm
  PRIVATE embree TBB::tbb fmt::fmt pace_warnings)
