# pace_trace: the Embree 3 ray tracer, drawing pace_world's frame descriptions. Embree and TBB are
# private: embree_device.h and the tile tracer live in src/, and the public headers (renderer,
# render stats) need only glm, pace_world and pace_image.
pace_add_library(pace_trace
  SOURCES src/aov_film.cpp src/camera_packet.cpp src/crypto_film.cpp src/deforming_meshes.cpp src/embree_device.cpp
          src/hit_filters.cpp src/instance_layer.cpp src/instance_motion.cpp src/material_mattes.cpp
          src/material_shading.cpp src/pixel_projection.cpp src/prototype_scene.cpp src/renderer.cpp src/shading.cpp
          src/still_layer.cpp src/surface.cpp src/tile_tracer.cpp
  PUBLIC pace_world pace_image glm::glm
  PRIVATE embree TBB::tbb fmt::fmt)
# The tracer's lane loops (ray generation, surfaces, shading) are written for the compiler to run
# in SIMD: sqrt must not set errno, and floating-point operations need not keep their trap flags.
target_compile_options(pace_trace PRIVATE -fno-math-errno -fno-trapping-math)
# The sanitizer build checks every ray packet before Embree traces it (ray_packet.h).
if(PACE_SANITIZE)
  target_compile_definitions(pace_trace PRIVATE PACE_CHECK_PACKETS)
endif()
