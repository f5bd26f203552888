#pragma once
// The built-in shapes as prototypes, in object space, centred at the origin.
// Every size must be positive and finite, else std::invalid_argument naming the parameter.

#include <glm/glm.hpp>

#include "pace/trace/frame_description.h"

namespace pace::render {

// Embree's analytic sphere primitive: exact silhouette, smooth normals.
Prototype make_sphere(double radius);

// An axis-aligned box with edge lengths size.x, size.y, size.z; flat faces (12 triangles).
Prototype make_box(glm::dvec3 size);

// A two-sided square patch in the plane y = 0, size.x along x and size.y along z (2 triangles).
Prototype make_plane(glm::dvec2 size);

// A closed cylinder around the y axis from y = -height/2 to +height/2, smooth side normals and
// flat caps, tessellated finely enough for previews.
Prototype make_cylinder(double radius, double height);

}  // namespace pace::render
