#pragma once
// A pace scene as a glTF 2.0 asset (docs/gltf-export.md):
//  - objects as nodes in the scene's hierarchy (a pivot becomes a child node "<name>/pivot"
//    holding the mesh and the children), shapes as meshes (spheres and cylinders tessellated so
//    their silhouettes stay within half a pixel at the scene's resolution), colours as materials;
//  - the camera as a camera node, lights as KHR_lights_punctual nodes (intensity × π);
//  - every motion baked as CUBICSPLINE keys at each frame n, time n / fps seconds, with in- and
//    out-tangents from anim's exact one-sided derivatives by the chain rule (a channel whose
//    curves only step becomes STEP keys).
//  - glTF assets the scene places (or is) with their own meshes, materials, textures, skins and
//    morph targets, their nodes below the placing object, their motion baked as pace plays it.
// What glTF (or tinygltf 2.7's writer) cannot hold is listed in GltfExport::notes.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "pace/scene/scene.h"

namespace pace::exporter {

enum class GltfContainer {
  text,    // .gltf: JSON with the buffer inside as a data: URI (one self-contained file)
  binary,  // .glb
};

// The container an output name asks for, by its extension (.gltf or .glb, any case). Throws
// InputError "<name>: expected a .gltf or .glb file name" otherwise.
GltfContainer gltf_container_for(const std::filesystem::path& output);

// Writes a whole glTF file (pace export's, pace retime's) atomically: a failure leaves no partial
// file and is bad input, InputError "cannot write the output: <reason>" (exit 2).
void write_gltf_output(const std::filesystem::path& output, std::span<const unsigned char> bytes);

struct GltfExport {
  std::vector<unsigned char> bytes;  // the whole file
  std::vector<std::string> notes;    // what was left out or approximated, one line each
  int nodes = 0;
  int triangles = 0;
  int animated_channels = 0;
  int keys_per_channel = 0;
};

// The tolerance the tessellation of spheres and cylinders keeps: their silhouettes stay within
// this many pixels of the true shape's at the scene's resolution, on every frame.
inline constexpr double silhouette_tolerance_pixels = 0.5;

// The scene as glTF. Loads its OBJ meshes (SceneError naming the object's file if one cannot be
// loaded) and reads its glTF assets again (gltf::AssetError naming the file). Throws InputError for
// a frame where the camera looks at its own position (docs/gltf-export.md).
GltfExport export_gltf(const scene::Scene& scene, GltfContainer container);

}  // namespace pace::exporter
