#pragma once
// The built-in shapes as prototypes, in object space, centred at the origin.
// Every size must be positive and finite, else std::invalid_argument naming the parameter.

#include <glm/glm.hpp>

#include "pace/world/frame_description.h"

namespace pace::world {

// Sides of the cylinder's polygonal cross-section that the renderer uses: silhouette error
// r(1 − cos(π/n)) is about 0.05 % of the radius, invisible at preview resolutions.
inline constexpr int cylinder_segments = 96;

// Embree's analytic sphere primitive: exact silhouette, smooth normals.
Prototype make_sphere(double radius);

// The sphere as a triangle mesh (for files that have no spheres, such as glTF): `segments`
// meridians (a multiple of 4, at least 8) and segments / 2 bands of equal latitude, every vertex on
// the sphere, smooth normals, counter-clockwise seen from outside. Throws std::invalid_argument
// for a bad radius or segment count.
Prototype make_sphere_mesh(double radius, int segments);

// An axis-aligned box with edge lengths size.x, size.y, size.z; flat faces (12 triangles).
Prototype make_box(glm::dvec3 size);

// A two-sided square patch in the plane y = 0, size.x along x and size.y along z (2 triangles).
Prototype make_plane(glm::dvec2 size);

// A closed cylinder around the y axis from y = -height/2 to +height/2, smooth side normals and
// flat caps; its cross-section a regular polygon of `segments` sides (at least 3) inscribed in the
// circle.
Prototype make_cylinder(double radius, double height, int segments = cylinder_segments);

}  // namespace pace::world
