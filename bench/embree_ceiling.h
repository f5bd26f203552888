#pragma once
// The ceiling for primary rays: Embree alone on the rays pace traces. One triangle mesh in one
// scene (no instance level, unless asked for: pace always traces through one), the same build
// quality and scene flags as pace's prototypes; rays
// generated in float for a whole 4x4 packet from a per-frame camera basis, traced with coherent
// rtcIntersect16 over 16x16-pixel tiles in parallel with TBB; no shading, no film (only the hits
// are counted, so the work cannot be optimised away).

#include <cstdint>
#include <memory>

#include "pace/world/frame_description.h"

namespace pace::bench {

class EmbreeCeiling {
 public:
  // Builds the BVH of `mesh`; with `instanced`, also a top-level scene holding one instance of it
  // (identity transform), which is then traced. Throws std::runtime_error if Embree fails.
  explicit EmbreeCeiling(const world::TriangleMesh& mesh, bool instanced = false);
  ~EmbreeCeiling();
  EmbreeCeiling(const EmbreeCeiling&) = delete;
  EmbreeCeiling& operator=(const EmbreeCeiling&) = delete;

  // Traces one pixel-centre ray per pixel of a width x height perspective image; returns how many
  // hit. The rays are width * height.
  std::uint64_t trace_frame(const world::CameraPose& camera, int width, int height) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pace::bench
