#pragma once
// The floor under pace's per-frame instance cost: Embree alone moving N instances. One small mesh
// in one scene, N instances of it in a top-level scene with the flags and build quality of pace's
// (renderer/trace/src/instance_layer.cpp: robust, medium). Each frame sets and commits every
// instance's transform and rebuilds the top-level BVH, as pace must when every object moves.

#include <memory>

namespace pace::bench {

class EmbreeTopLevel {
 public:
  // N >= 1 instances on a square grid. Throws std::runtime_error if Embree fails.
  explicit EmbreeTopLevel(int instances);
  ~EmbreeTopLevel();
  EmbreeTopLevel(const EmbreeTopLevel&) = delete;
  EmbreeTopLevel& operator=(const EmbreeTopLevel&) = delete;

  // Moves every instance to where it is at `frame` (each turns on its own small circle) and
  // commits the top-level scene.
  void move_to(int frame);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pace::bench
