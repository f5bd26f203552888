# pace_world: what a frame shows, with every motion evaluated — camera pose, lights, meshes,
# materials, prototypes, instances (frame_description.h), the camera's rays and projection, the
# built-in shapes and the render limits. glm only: the loaders and the exporter use it without
# reaching Embree; pace_trace draws it.
pace_add_library(pace_world
  SOURCES src/camera.cpp src/frame_description.cpp src/look_at.cpp src/shapes.cpp
  PUBLIC glm::glm
  PRIVATE fmt::fmt)
