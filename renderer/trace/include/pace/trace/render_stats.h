#pragma once
// What one Renderer::render call cost.

#include <cstdint>

namespace pace::trace {

struct FrameStats {
  std::uint64_t rays = 0;          // primary_rays + shadow_rays
  std::uint64_t primary_rays = 0;  // camera rays, one per pixel sample
  std::uint64_t shadow_rays = 0;   // occlusion rays towards directional and point lights
  double trace_seconds = 0;        // wall time tracing and shading the tiles
  double setup_seconds = 0;        // wall time preparing the frame for tracing: checking it, updating
                                   // instance transforms and the top-level BVH, per-instance shading data
  double deform_seconds = 0;       // of setup_seconds: writing deformed vertices and refitting their BVHs
  double instance_seconds = 0;     // of setup_seconds: committing moved instances and rebuilding the
                                   // top-level BVH over all of them (Embree's part of the non-ray cost)
};

}  // namespace pace::trace
