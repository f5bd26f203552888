# renderer: everything between anim's motions and files on disk, as four libraries with one job each.
#   pace_image     images in memory, EXR/PNG files (OpenImageIO), frame patterns and lists, sRGB,
#                  atomic file writes
#   pace_trace     the Embree 3 ray tracer (TBB): prototypes, instances, camera, tiles, shading
#   pace_gltf      glTF 2.0 assets (tinygltf) to prototypes, materials, skins and anim curves
#   pace_scene     scene files (JSON) and OBJ meshes to anim motions and geometry; a scene at a frame
#   pace_sequence  the one sequence pipeline: evaluate, trace, encode on a writer thread, atomic write
#   pace_export    a scene written as glTF 2.0 (tinygltf): meshes, materials, camera, lights, baked keys
# anim knows nothing of any of them; each uses only the ones listed before it.
add_subdirectory(base)
add_subdirectory(image)
add_subdirectory(world)
add_subdirectory(trace)
add_subdirectory(gltf)
add_subdirectory(scene)
add_subdirectory(sequence)
add_subdirectory(export)
