# pace_gltf: glTF 2.0 files (tinygltf) read into pace's types — meshes as prototypes with
# materials, morph targets and skin weights, nodes, skins, cameras, KHR_lights_punctual lights and
# animations as anim curves — every accessor checked before it is read. pace_scene turns an asset
# into scene objects; this library knows nothing of scenes.
pace_add_library(pace_gltf
  SOURCES src/accessor_bytes.cpp src/accessor_reader.cpp src/animation_builder.cpp src/asset_error.cpp
          src/glb_container.cpp src/gltf_document.cpp src/gltf_loader.cpp src/json_checks.cpp
          src/material_table.cpp src/mesh_builder.cpp src/scene_graph.cpp src/schema_types.cpp
          src/texture_decode.cpp
  PUBLIC pace_anim pace_world pace_base pace_image glm::glm
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json fmt::fmt)
