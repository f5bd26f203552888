# pace_scene: scene files (JSON, docs/scene-format.md), glTF assets (pace_gltf) and OBJ meshes read
# into anim motions and world prototypes; a scene evaluated at a frame into a world::FrameDescription.
pace_add_library(pace_scene
  SOURCES src/asset_framing.cpp src/asset_scene.cpp src/channel_reader.cpp src/json_locations.cpp
          src/json_reader.cpp src/mesh_deformation.cpp src/mesh_loader.cpp src/motion_reader.cpp
          src/scene_error.cpp src/scene_evaluator.cpp src/scene_files.cpp src/scene_loader.cpp
  PUBLIC pace_anim pace_world pace_gltf pace_base pace_image glm::glm
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt tinyobjloader::tinyobjloader TBB::tbb)
