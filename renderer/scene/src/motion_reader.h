#pragma once
// Reading point motions (object and camera positions) from scene JSON: a fixed point, a keyed
// vector channel, or a path with a timing and an arc-length method.

#include "channel_reader.h"
#include "json_reader.h"
#include "pace/anim/path.h"
#include "pace/scene/scene.h"

namespace pace::scene {

struct MotionContext {
  const TimingNames& timings;
  int frame_start;  // the scene's frame range: the default interval of a timing
  int frame_end;
};

// [x, y, z]; {"knots": [[u, [x, y, z]], ...]}; or {"path": {...}, "timing": {...}, "arc_length": {...}}.
PointMotion read_point_motion(const JsonValue& value, const MotionContext& context);

// {"type": "catmull-rom" | "hermite" | "bspline", "points": [...], "tangents": [...], "params": [...]}
anim::Path read_path(const JsonValue& value);

}  // namespace pace::scene
