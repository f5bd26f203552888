#pragma once
// The frames a sequence renders, described in turn, with what their passes need: for the motion
// pass each frame's successor (where every object is one frame later), which becomes the next
// frame's own description when frames are consecutive, so each frame is evaluated once; for
// Cryptomatte each instance's object ID and the layers' header attributes (CryptoObject's, and
// CryptoMaterial's where the prototypes have materials: pace/trace/material_mattes.h).

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pace/image/aov.h"
#include "pace/image/image.h"
#include "pace/scene/scene.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/trace/frame_passes.h"
#include "pace/world/frame_description.h"

namespace pace::sequence {

class FrameSource {
 public:
  // Reads the materials of `prototypes.prototypes` (construct it before they move to the renderer);
  // later only its object_prototype.
  FrameSource(const scene::Scene& scene, const scene::ScenePrototypes& prototypes, double shutter,
              const image::AovSelection& aovs);

  // Describes `frame` (and what its passes need).
  void advance(int frame);
  [[nodiscard]] const world::FrameDescription& frame() const noexcept { return current_->description; }
  [[nodiscard]] const trace::FramePasses* passes() const noexcept { return &passes_; }
  // Draws frame()'s instances flat, each in its scene object's colour (`per_object`, one per
  // Scene::objects entry): world::FrameDescription::flat_colors.
  void set_flat_colors(const std::vector<glm::vec3>& per_object);
  // Sets the passes' header attributes (Cryptomatte's manifest) of a frame rendered from frame().
  void annotate(image::Image& image) const;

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
  image::AovSelection aovs_;
  std::vector<bool> still_;        // per scene object: placed the same at every time (pace/sequence/still_objects.h)
  std::vector<float> object_ids_;  // per scene object: its name's Cryptomatte ID
  std::vector<std::pair<std::string, std::string>> attributes_;
  std::optional<Described> current_, following_;
  trace::FramePasses passes_;
};

}  // namespace pace::sequence
