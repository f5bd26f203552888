// Still objects: a path shorter than 1e-6 of the scene's extent has no cv worth printing. The
// extent and the lengths are set by construction: one object travels 10 units along x (so the
// extent, the diagonal of the box of every origin, is at least 10 and the threshold at least 1e-5),
// one wobbles within 1e-7 under the uneven parametric timing (a cv of its noise would be large),
// one travels 1e-3 (well over the threshold: measured as before).
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "pace/measure/speed_report.h"
#include "pace/measure/speed_samples.h"
#include "pace/measure/still_objects.h"
#include "pace/scene/scene_loader.h"

using namespace pace;

namespace {

const char* const still_scene = R"({"fps": 24, "frames": {"start": 1, "end": 25},
  "image": {"width": 64, "height": 64, "samples": 1},
  "camera": {"projection": "orthographic", "position": [0, 10, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "height": 12},
  "lights": [{"type": "ambient", "color": [1, 1, 1]}],
  "objects": [
    {"name": "traveller", "shape": "sphere", "radius": 0.5,
     "position": {"path": {"type": "catmull-rom", "points": [[-5, 0, 0], [0, 0, 0], [5, 0, 0]]}}},
    {"name": "wobbler", "shape": "sphere", "radius": 0.5,
     "position": {"path": {"type": "catmull-rom", "points": [[1, 0, 1], [1.00000001, 0, 1], [1.0000001, 0, 1], [1.00000011, 0, 1]]},
                  "timing": {"type": "parametric"}}},
    {"name": "creeper", "shape": "sphere", "radius": 0.5,
     "position": {"path": {"type": "catmull-rom", "points": [[2, 0, 2], [2.0001, 0, 2], [2.001, 0, 2]]},
                  "timing": {"type": "parametric"}}}
  ]})";

std::vector<int> all_frames() {
  std::vector<int> frames;
  for (int f = 1; f <= 25; ++f) frames.push_back(f);
  return frames;
}

}  // namespace

TEST_CASE("a path shorter than 1e-6 of the scene's extent is still: cv 0, never uneven", "[measure]") {
  const scene::Scene scene = scene::parse_scene(still_scene, "still.json");
  const std::vector<measure::ObjectSpeed> objects = measure::measure_speeds(scene, all_frames());
  REQUIRE(objects.size() == 3);
  // The origins span x in [-5, 5] and z in [0, 2] at least: the extent is at least 10.
  CHECK(measure::scene_extent(scene, all_frames()) >= 10.0);
  CHECK_FALSE(objects[0].summary.still);
  CHECK(objects[1].length < 2e-7);
  CHECK(objects[1].summary.still);
  CHECK(objects[1].summary.cv == 0.0);
  CHECK(objects[1].summary.max_deviation == 0.0);
  CHECK_FALSE(objects[2].summary.still);  // 1e-3 long: measured, uneven under parametric timing
  CHECK(objects[2].summary.cv > 0.01);

  const nlohmann::json json = measure::speed_json("still.json", objects);
  CHECK(json["objects"][1]["summary"]["still"] == true);
  CHECK(json["objects"][1]["summary"]["cv"].is_number());
  CHECK(json["objects"][1]["summary"]["cv"] == 0.0);
  CHECK(json["objects"][0]["summary"]["still"] == false);
  const std::string table = measure::speed_table("still.json", objects);
  CHECK(table.find("summary: still") != std::string::npos);
}

TEST_CASE("the still threshold: a zero length is still, the threshold itself is not", "[measure]") {
  CHECK(measure::is_still(0.0, 0.0));
  CHECK(measure::is_still(0.0, 10.0));
  CHECK(measure::is_still(0.99e-5, 10.0));
  CHECK_FALSE(measure::is_still(1e-5, 10.0));
  CHECK_FALSE(measure::is_still(1.0, 0.0));
}
