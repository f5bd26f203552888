# renderer: everything between anim's motions and files on disk, as eight libraries with one job each.
#   pace_base      what every boundary shares: InputError (bad input, exit 2), atomic file writes,
#                  the "did you mean" match, the JSON text checks of the glTF and scene readers
#   pace_image     images in memory, EXR/PNG files (OpenImageIO), frame patterns and lists, sRGB
#   pace_world     what a frame shows, no Embree: camera pose, lights, meshes, materials,
#                  prototypes, instances; the camera's rays, the one look-at basis, shapes, limits
#   pace_trace     the Embree 3 ray tracer (TBB): BVHs of prototypes, instances, tiles, shading
#   pace_gltf      glTF 2.0 assets (tinygltf) to prototypes, materials, skins and anim curves
#   pace_scene     scene files (JSON) and OBJ meshes to anim motions and geometry; a scene at a frame
#   pace_sequence  the one sequence pipeline: evaluate, trace, encode on a writer thread, atomic write
#   pace_export    a scene written as glTF 2.0 (tinygltf): meshes, materials, camera, lights, baked keys
# anim knows nothing of any of them; each uses only the ones listed before it, and pace_gltf,
# pace_scene and pace_export none of pace_trace (nor Embree).
# Each library's code is in namespace pace::<its folder> — except renderer/export's, pace::exporter:
# `export` is a C++ keyword, so it cannot name a namespace.
add_subdirectory(base)
add_subdirectory(image)
add_subdirectory(world)
add_subdirectory(trace)
add_subdirectory(gltf)
add_subdirectory(scene)
add_subdirectory(sequence)
add_subdirectory(export)
