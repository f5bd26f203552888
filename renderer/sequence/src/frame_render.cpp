#include "pace/sequence/frame_render.h"

#include <tbb/task_arena.h>

#include "pace/scene/scene_evaluator.h"
#include "pace/trace/renderer.h"

namespace pace::sequence {

image::Image render_frame(const PreparedRender& prepared, int frame) {
  const trace::RenderSettings& settings = prepared.job.settings;
  trace::Renderer renderer(prepared.prototypes.prototypes, settings);
  // Evaluated on no more threads than it is traced, as render_sequence() does.
  tbb::task_arena evaluation_arena(settings.threads == 0 ? tbb::task_arena::automatic : settings.threads);
  world::FrameDescription description;
  evaluation_arena.execute([&] {
    description =
        scene::describe_frame(prepared.scene, prepared.prototypes, static_cast<double>(frame), settings.shutter);
  });
  return renderer.render(description);
}

}  // namespace pace::sequence
