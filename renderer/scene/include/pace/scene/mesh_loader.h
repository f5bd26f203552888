#pragma once
// Wavefront OBJ files as prototypes (tinyobjloader).

#include <string>

#include "pace/world/frame_description.h"

namespace pace::scene {

// Loads every shape of the OBJ at `path` into one triangle mesh (polygons are fan-triangulated,
// materials ignored). Per-vertex normals are kept when every face corner has one, otherwise the
// mesh is shaded with geometric normals. The prototype is named after the file.
// Throws std::runtime_error "<path>: <reason>" if the file is missing or unreadable, if the parser
// fails, if a face refers to a vertex or normal that does not exist, if a coordinate is not
// finite, or if there is not a single triangle.
world::Prototype load_obj_mesh(const std::string& path);

}  // namespace pace::scene
