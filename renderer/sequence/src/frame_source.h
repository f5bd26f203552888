#pragma once
// The frames a sequence renders, described in turn; with the motion pass each frame's successor
// too (where every object is one frame later), which becomes the next frame's own description when
// frames are consecutive, so each frame is evaluated once.

#include <cstddef>
#include <optional>
#include <vector>

#include "pace/scene/scene.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/trace/next_frame.h"
#include "pace/world/frame_description.h"

namespace pace::sequence {

class FrameSource {
 public:
  // `with_next`: also describe frame + 1 while it is within the scene's range (the motion pass).
  FrameSource(const scene::Scene& scene, const scene::ScenePrototypes& prototypes, double shutter, bool with_next);

  // Describes `frame` (and its successor).
  void advance(int frame);
  [[nodiscard]] const world::FrameDescription& frame() const noexcept { return current_->description; }
  // The successor with each instance's counterpart, or null (no motion pass, or the range's last frame).
  [[nodiscard]] const trace::NextFrame* next() const noexcept { return following_ ? &next_ : nullptr; }

 private:
  struct Described {
    int number = 0;
    world::FrameDescription description;
    std::vector<std::size_t> objects;  // each instance's scene object
  };
  Described describe(int frame) const;

  const scene::Scene& scene_;
  const scene::ScenePrototypes& prototypes_;
  double shutter_;
  bool with_next_;
  std::optional<Described> current_, following_;
  trace::NextFrame next_;
};

}  // namespace pace::sequence
