#pragma once
// pace speed for objects a glTF animation moves (docs/gltf.md, "pace speed ASSET --json"): the
// world trajectory of the node's origin — position, rotation and arc length per frame.

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "pace/measure/speed_samples.h"
#include "pace/scene/scene.h"

namespace pace::measure {

// Measures animated object `index` at `frames` (ascending, at least one): per frame its time
// (seconds), world position of its origin, world rotation, s = arc length of the trajectory from
// the first frame, and the steps between frames; `length` over the whole range.
ObjectSpeed measure_node_speed(const scene::Scene& scene, std::size_t index, const std::vector<int>& frames);

// The rotation of a world matrix as a unit quaternion [x, y, z, w] with scale removed: the columns
// of its 3x3 part normalised (a negative determinant negating the first, as three.js's
// Matrix4.decompose does), the sign chosen so that w >= 0. Identity for a degenerate matrix.
glm::dvec4 world_rotation(const glm::dmat4& world) noexcept;

}  // namespace pace::measure
