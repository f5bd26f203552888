# pace_export: a scene written out as glTF 2.0 through tinygltf's writer — shapes as meshes,
# colours as materials, the camera and lights as nodes, every motion baked to CUBICSPLINE keys at
# each frame with exact tangents (docs/gltf-export.md); and `pace retime`: a glTF asset's node retimed by
# distance, the rest of the file kept as tinygltf read it. tinygltf stays private: the public header
# speaks of scenes and bytes.
pace_add_library(pace_export
  SOURCES src/asset_export.cpp src/gltf_buffer.cpp src/gltf_export.cpp src/gltf_retime.cpp src/key_sampler.cpp
          src/motion_keys.cpp src/retime_keys.cpp src/retime_timing.cpp src/tessellation.cpp src/world_origin.cpp
  PUBLIC pace_scene pace_gltf pace_world pace_base pace_image pace_anim glm::glm
  PRIVATE TinyGLTF::TinyGLTF fmt::fmt pace_version)
