#pragma once
// Scenes the export tests bake besides the shipped ones (tests/export/scenes/):
//  - features.json: a jointed crane on a moving base, seen by a camera on a path looking at a moving
//    point: hierarchy three deep with pivots; keyed positions with linear kinks at frames; a hinge,
//    Euler angles on a linear timing curve (kinks at frame 12), a broken user tangent at frame 10;
//    scale mixing constant and curve components; a B-spline path under a distance-time timing that
//    starts late (kinks at frames 4 and 20); a step channel; an ease on the camera path;
//    directional, point (colour above 1) and ambient lights; a colour that changes.
//  - one_frame.json: a scene of one frame, whose export is a pose without keys.
//  - two_limbs.json: scenes/assets/limb.glb (a skinned limb) placed twice, once still and once on a
//    moving, turning, scaled object with a pivot: one mesh, two skins.

#include <string>

#include "pace/scene/scene.h"
#include "pace/scene/scene_loader.h"

namespace pace::test {

inline scene::Scene export_test_scene(const std::string& name) {
  return scene::load_scene(std::string(PACE_SOURCE_DIR) + "/tests/export/scenes/" + name);
}

}  // namespace pace::test
