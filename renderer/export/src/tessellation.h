#pragma once
// How finely the export tessellates spheres and cylinders, which pace renders exactly (spheres) or
// at a fixed 96 sides (cylinders) but glTF can only hold as triangles. A regular n-gon inscribed in
// a circle of radius r lies within its sagitta r(1 − cos(π/n)) of the circle, and a convex mesh
// inscribed in a sphere lies within (1 − d_min)·r of it, d_min the least distance from the centre
// to a face's plane. The silhouette of a shape inside the true one and outside the shape shrunk by
// that depth stays within the depth, times the pixels a scene unit covers there: so n is the
// least that keeps depth × pixels per unit ≤ the tolerance on every frame.

#include <span>
#include <vector>

#include "pace/scene/scene.h"

namespace pace::exporter {

// Beyond this, a shape that comes too close to the camera (or behind it) is left coarser and the
// export says so: 512 meridians make a sphere of 262,144 triangles.
inline constexpr int max_tessellation_segments = 512;

// The least n (a multiple of 4, at least 8) whose sagitta r(1 − cos(π/n)) is at most
// `tolerance_pixels` for a circle of `radius_pixels`; max_tessellation_segments at most.
int circle_segments(double radius_pixels, double tolerance_pixels) noexcept;

// How deep a sphere mesh of `segments` meridians (make_sphere_mesh) sinks below the unit sphere:
// 1 − the least distance from the centre to the plane of one of its triangles.
double sphere_mesh_depth(int segments) noexcept;

// The least multiple of 4 (at least 8) whose sphere mesh depth × radius_pixels is at most
// `tolerance_pixels`; max_tessellation_segments at most.
int sphere_segments(double radius_pixels, double tolerance_pixels) noexcept;

// Per object, the largest number of pixels one unit of its object space covers on any of `frames`:
// the largest stretch of its world transform (bounded by √(‖A‖₁‖A‖∞)) times the camera's
// magnification at the nearest depth of a sphere of `bounding_radius[i]` about its origin
// (perspective: f / depth · sec of the widest ray's angle; orthographic: height / view height).
// +infinity when that sphere reaches the camera's plane.
std::vector<double> object_pixel_scales(const scene::Scene& scene, std::span<const double> bounding_radius,
                                        std::span<const double> frames);

}  // namespace pace::exporter
