#pragma once
// The ray tracer: Embree BVHs built once per prototype, instances placed per frame, tiles traced
// in parallel with coherent ray packets, Lambert shading with hard shadows.

#include <memory>
#include <vector>

#include "pace/image/aov.h"
#include "pace/image/image.h"
#include "pace/trace/frame_passes.h"
#include "pace/trace/render_stats.h"
#include "pace/world/frame_description.h"
#include "pace/world/render_limits.h"

namespace pace::trace {

struct RenderSettings {
  int width = world::default_image_width;    // pixels
  int height = world::default_image_height;  // pixels
  int samples = world::default_samples;      // per pixel, stratified; 1 = the pixel centre
  int threads = 0;                           // 0 = all cores
  double shutter = 0;                        // > 0 enables motion blur between Instance::transform_open and _close;
                                             // the length itself is the caller's business (it chose the transforms)
  // Instances marked still (world::Instance::still) traced baked into world space, in a scene of
  // their own (still_layer.h). Off: measured slower than the instanced top level on the preview and
  // on 1,000 still boxes (bench/still_benchmark, bench/README.md), so they stay instanced unless asked.
  bool bake_still = false;
};

class Renderer {
 public:
  // Builds one BVH per prototype. Throws std::invalid_argument for invalid settings or a
  // malformed prototype (naming it and what is wrong), std::runtime_error with Embree's message
  // if Embree fails.
  // `aovs`: the passes each frame carries beside the beauty (Image::aovs).
  Renderer(std::vector<world::Prototype> prototypes, RenderSettings settings, image::AovSelection aovs = {});
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders one frame: only the instance transforms and the top-level BVH are updated. The image
  // depends only on `frame` and the settings, never on the thread count. Throws
  // std::invalid_argument for an instance naming a missing prototype or with a non-finite or
  // singular transform, or for an invalid camera; std::runtime_error if Embree fails.
  // With passes, `next` says where each instance is next frame (null: motion 0) and its object's
  // Cryptomatte ID (required for that pass). `storage`, a spent image, lends its pixel memory when
  // it holds as many pixels (a sequence reuses its written frames' memory); its contents do not matter.
  // Call from one thread at a time.
  image::Image render(const world::FrameDescription& frame, FrameStats* stats = nullptr,
                      const FramePasses* next = nullptr, image::Image storage = {});

  [[nodiscard]] const RenderSettings& settings() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pace::trace
