// Which scene objects are still (pace/sequence/still_objects.h), against a scene whose answer is
// read off its text by hand: fixed values are still, anything keyed or on a path moves, and so does
// every child of a moving parent.
#include <catch2/catch.hpp>

#include <string>

#include "pace/scene/scene_loader.h"
#include "pace/sequence/still_objects.h"

using namespace pace;

TEST_CASE("still objects are those whose channels and parents' channels are all fixed", "[sequence][still]") {
  const scene::Scene scene = scene::parse_scene(R"({
    "camera": {"projection": "perspective", "position": {"knots": [[1, [0, 0, 9]], [48, [3, 0, 9]]]}, "look_at": [0, 0, 0]},
    "objects": [
      {"name": "fixed", "shape": "box", "position": [1, 2, 3], "scale": [2, 1, 1],
       "rotation": {"type": "hinge", "axis": [0, 1, 0], "angle": 30}},
      {"name": "keyed", "shape": "sphere", "position": {"knots": [[1, [0, 0, 0]], [48, [1, 0, 0]]]}},
      {"name": "child_of_keyed", "shape": "box", "parent": "keyed", "position": [0, 1, 0]},
      {"name": "on_a_path", "shape": "sphere",
       "position": {"path": {"type": "catmull-rom", "points": [[0, 0, 0], [1, 0, 0], [2, 1, 0]]},
                    "timing": {"type": "constant-speed"}}},
      {"name": "keyed_scale", "shape": "box", "scale": [{"knots": [[1, 1], [48, 2]]}, 1, 1]},
      {"name": "keyed_euler", "shape": "box", "rotation": {"type": "euler", "order": "ZX", "angles": [10, {"knots": [[1, 0], [9, 5]]}]}},
      {"name": "fixed_euler", "shape": "box", "rotation": {"type": "euler", "order": "ZX", "angles": [10, 20]}},
      {"name": "changing_colour", "shape": "box", "position": [0, 0, -2],
       "color": {"knots": [[1, [1, 0, 0]], [48, [0, 0, 1]]]}},
      {"name": "child_of_fixed", "shape": "sphere", "parent": "fixed", "position": [0, 1, 0]}
    ]})",
                                                "still.json");
  const std::vector<bool> expected = {true, false, false, false, false, false, true, true, true};
  CHECK(sequence::still_objects(scene) == expected);
}
