#pragma once
// Ways to give Embree 3 N moving objects every frame, timed on the same rays: the measured case for
// how pace's top level is built (renderer/trace/src/instance_layer.cpp). Each is a bare-Embree
// scene of N small spheres on a grid, each on its own small circle: frame_benchmark's instances/N
// scene, without pace. A frame is an update (every object moved, the scene committed) and a trace
// (640x360 camera rays in 4x4 packets over TBB tiles, one shadow packet per packet that hit).
//
//   rebuilt_instances        what pace does: a sphere in its own scene, N instances of it in a
//                            top-level scene (robust, medium), whose BVH Embree rebuilds each frame.
//   refitted_user_instances  the top level as one user geometry whose primitives are the instances,
//                            built with RTC_BUILD_QUALITY_REFIT in a dynamic scene so that Embree
//                            refits it; rays reach the sphere through intersect and occluded
//                            callbacks that transform them and call rtcIntersect/rtcOccluded on
//                            the sphere's scene (Embree 3's way to instance through user geometry).
//   refitted_points          no instances: N world-space sphere points in one geometry, refitted.
//                            Only possible where every object is a shape Embree holds in world
//                            space (here spheres moved rigidly).

#include <cstdint>
#include <memory>

namespace pace::bench {

enum class TopLevelKind { rebuilt_instances, refitted_user_instances, refitted_points };

class MovingSpheres {
 public:
  // Throws std::runtime_error if Embree fails or count < 1.
  MovingSpheres(TopLevelKind kind, int count);
  ~MovingSpheres();
  MovingSpheres(const MovingSpheres&) = delete;
  MovingSpheres& operator=(const MovingSpheres&) = delete;

  // Moves every sphere to where it is at `frame` and commits the scene.
  void move_to(int frame);

  // Traces the frame (width x height, multiples of 16 and 8); returns the camera rays that hit
  // plus the shadow rays that were blocked, so that the kinds can be checked against each other.
  std::uint64_t trace(int width, int height) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pace::bench
