#pragma once
// A render as a caller asks for it, in plain values — the scene, the frames, where they go, the
// image overrides — and the same render prepared: the scene loaded, its geometry built, every value
// checked. `pace render`, `review`, `serve` and `farm` (and anything else that renders a sequence)
// fill a RenderRequest and hand the PreparedRender to the one pipeline (sequence_render.h).

#include <optional>
#include <string>
#include <vector>

#include "pace/scene/asset_scene.h"
#include "pace/scene/scene.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/sequence/sequence_render.h"

namespace pace::sequence {

// The EXR compression a render writes unless asked for another (lossless).
inline constexpr const char* default_exr_compression = "zip";

struct RenderRequest {
  std::string scene;   // scene file or glTF asset; empty: the default preview scene (scene_path.h)
  std::string frames;  // frame list, e.g. "1-48x2,60"; empty: the scene's range
  std::string output;  // pattern; empty: out/<scene name>.####.exr
  std::optional<int> width, height, samples;
  int threads = 0;  // 0: all cores
  bool skip_existing = false;
  std::optional<double> shutter;  // frames
  std::string exr_compression = default_exr_compression;
  std::string aov;            // passes beside the beauty, "depth,normal,motion" (pace/image/aov.h); EXR, lossless only
  scene::AssetOptions asset;  // glTF assets: camera, animation, fps (docs/gltf.md)
  bool in_memory = false;     // frames are returned (frame_render.h), not written: no output is checked
};

// A render ready to run: the scene loaded, its geometry built, every value checked.
struct PreparedRender {
  std::string scene_file;  // where the scene was read from
  scene::Scene scene;
  scene::ScenePrototypes prototypes;
  SequenceJob job;
};

// Loads the scene and checks every value, before any frame is rendered. Throws InputError
// (SceneError included) naming what is wrong.
PreparedRender prepare_render(const RenderRequest& request);

// The request as `pace render` arguments (scene first, then each value that was set), so another
// process — a farm task — renders exactly the same frames. `frames` replaces the frame list.
std::vector<std::string> render_arguments(const RenderRequest& request, const std::string& frames);

// Width and height 1..max_image_side, samples 1..max_samples, shutter 0..max_shutter frames
// (render_limits.h). Throws InputError.
void check_image_settings(int width, int height, int samples, double shutter);

// Every frame of the scene's range, first to last.
std::vector<int> scene_frame_range(const scene::Scene& scene);

// A frame list ("1-48x2,60"), or the scene's range when `spec` is empty. Throws InputError naming
// --frames.
std::vector<int> requested_frames(const std::string& spec, const scene::Scene& scene);

}  // namespace pace::sequence
