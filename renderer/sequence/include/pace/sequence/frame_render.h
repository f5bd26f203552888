#pragma once
// One frame of a prepared render in memory instead of on disk (the Python module's Scene.render):
// evaluated and traced as render_sequence() does, the image it would hand its writer.

#include "pace/image/image.h"
#include "pace/sequence/render_request.h"

namespace pace::sequence {

// Frame `frame` of `prepared` (from prepare_render(), with in_memory set when nothing is to be
// written), with prepared.job.settings. Builds the scene's BVHs, so it costs as much as the first
// frame of a sequence. Throws std::invalid_argument or std::runtime_error as trace::Renderer does.
image::Image render_frame(const PreparedRender& prepared, int frame);

}  // namespace pace::sequence
