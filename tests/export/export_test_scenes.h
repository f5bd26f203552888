#pragma once
// Scenes the export tests bake: one inline scene with every kind of motion pace has, and the
// shipped ones.

#include <string>

namespace pace::test {

// A jointed crane on a moving base, seen by a camera on a path looking at a moving point:
// hierarchy three deep with pivots; keyed positions with linear kinks at frames; a hinge, Euler
// angles on a linear timing curve (kinks at frames 12), a broken user tangent at frame 10; scale;
// a B-spline path under a distance-time timing that starts late (kinks at frames 4 and 20); a step
// channel; an ease on the camera path; directional and point lights; a colour that changes.
inline const std::string feature_scene = R"({
  "fps": 24, "frames": {"start": 1, "end": 24}, "image": {"width": 320, "height": 180},
  "timings": {"slow": {"knots": [[1, 1], [12, 6], [24, 24]], "slopes": "linear", "interpolation": "linear"}},
  "camera": {"projection": "perspective", "fov_y": 40,
             "position": {"path": {"type": "catmull-rom", "points": [[-6, 3, 8], [0, 4, 9], [6, 3, 7]]},
                          "timing": {"type": "ease-in-out"}},
             "look_at": {"knots": [[1, [0, 0.5, 0]], [24, [1, 1, -1]]]}},
  "lights": [{"type": "directional", "direction": [-1, -2, -1], "intensity": 1.5},
             {"type": "point", "position": [2, 4, 2], "color": [2, 1, 0.5], "intensity": 3},
             {"type": "ambient", "color": [0.1, 0.1, 0.1]}],
  "objects": [
    {"name": "base", "shape": "cylinder", "radius": 1, "height": 0.4,
     "position": {"knots": [[1, [0, 0.2, 0]], [12, [1, 0.2, 0]], [24, [1, 0.2, 2]]], "interpolation": "linear"},
     "rotation": {"type": "hinge", "axis": [0, 1, 0], "angle": {"knots": [[1, 0], [24, 180]]}}},
    {"name": "arm", "shape": "box", "size": [0.3, 2, 0.3], "parent": "base", "pivot": [0, -1, 0],
     "position": [0, 0.2, 0], "color": {"knots": [[1, [1, 0, 0]], [24, [0, 0, 1]]]},
     "rotation": {"type": "euler", "order": "ZX", "timing": "slow",
                  "angles": [{"knots": [[1, 20], [24, -40]]}, {"knots": [[1, 0], [12, 30], [24, 10]]}]},
     "scale": [1, {"knots": [[1, 1], [24, 1.5]]}, 1]},
    {"name": "hand", "shape": "sphere", "radius": 0.3, "parent": "arm", "position": [0, 1, 0],
     "rotation": {"type": "hinge", "axis": [1, 0, 0],
                  "angle": {"knots": [{"u": 1, "value": 0}, {"u": 10, "value": 40, "in_slope": 8, "out_slope": -2},
                                      {"u": 24, "value": 0}]}}},
    {"name": "runner", "shape": "sphere", "radius": 0.25,
     "position": {"path": {"type": "bspline", "points": [[-3, 0.3, 2], [-1, 0.3, 4], [1, 0.3, 1], [3, 0.3, 3]]},
                  "timing": {"type": "distance-time", "knots": [[4, 0], [10, 0.5], [20, 1]]}}},
    {"name": "blinker", "shape": "box", "size": [0.5, 0.5, 0.5],
     "position": {"knots": [[1, [3, 0, -2]], [8, [3, 1, -2]], [16, [3, 0, -2]]], "interpolation": "step"}}
  ]
})";

}  // namespace pace::test
