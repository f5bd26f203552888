// A scene at a frame: channels evaluated, hierarchies flattened, in closed form.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>

#include <glm/glm.hpp>

#include "pace/scene/scene_evaluator.h"
#include "pace/scene/scene_loader.h"

using namespace pace::image;
using namespace pace::world;
using namespace pace::scene;

namespace {

Scene scene_with_objects(const std::string& objects, const std::string& extra = "") {
  return parse_scene(R"({"camera": {"projection": "perspective", "position": [0, 2, 6], "look_at": [0, 0, 0]},)" +
                         extra + R"("objects": [)" + objects + "]}",
                     "test.json");
}

glm::dvec3 apply(const glm::dmat4& m, glm::dvec3 p) { return glm::dvec3(m * glm::dvec4(p, 1.0)); }

void check_near(glm::dvec3 actual, glm::dvec3 expected, double tolerance = 1e-12) {
  INFO("actual " << actual.x << " " << actual.y << " " << actual.z << ", expected " << expected.x << " " << expected.y
                 << " " << expected.z);
  CHECK(glm::length(actual - expected) <= tolerance);
}

}  // namespace

TEST_CASE("a parent's rotation moves its child", "[scene][hierarchy]") {
  // The parent turns about z from 0 to 90 degrees over frames 1..2; the child sits 2 units along
  // the parent's x axis, so at frame 2 it is 2 units up the world y axis from the parent.
  const Scene scene = scene_with_objects(R"(
      {"name": "parent", "shape": "box", "position": [1, 0, 0],
       "rotation": {"type": "hinge", "axis": [0, 0, 1], "angle": {"knots": [[1, 0], [2, 90]], "interpolation": "linear"}}},
      {"name": "child", "shape": "sphere", "parent": "parent", "position": [2, 0, 0]})");
  check_near(apply(world_transforms(scene, 1)[1], {0, 0, 0}), {3, 0, 0});
  check_near(apply(world_transforms(scene, 2)[1], {0, 0, 0}), {1, 2, 0});
  // Half way the hinge is at 45 degrees.
  const double h = 2 / std::sqrt(2.0);
  check_near(apply(world_transforms(scene, 1.5)[1], {0, 0, 0}), {1 + h, h, 0});
}

TEST_CASE("hundreds of objects listed children first: every chain follows its root", "[scene][hierarchy]") {
  // 10 chains of 30 objects, each object one unit along its parent's x axis and listed before its
  // parent (so evaluation order is not file order). Each chain's root stands at (0, 0, c) and turns
  // about z from 0 to 90 degrees over frames 1..2: the object 29 - m links below it is at
  // (0, 0, c) + Rz(angle) (29 - m, 0, 0). Enough objects that they are evaluated in parallel tasks.
  constexpr int chains = 10, links = 30;
  std::ostringstream objects;
  for (int c = 0; c < chains; ++c) {
    for (int m = 0; m < links; ++m) {
      const int n = c * links + m;
      objects << (n > 0 ? "," : "") << R"({"name": "o)" << n << R"(", "shape": "sphere", "radius": 0.1, )";
      if (m + 1 < links) {
        objects << R"("position": [1, 0, 0], "parent": "o)" << n + 1 << R"("})";
      } else {
        objects
            << R"("position": [0, 0, )" << c
            << R"(], "rotation": {"type": "hinge", "axis": [0, 0, 1], "angle": {"knots": [[1, 0], [2, 90]], "interpolation": "linear"}}})";
      }
    }
  }
  const Scene scene = scene_with_objects(objects.str());
  const double h = 1 / std::sqrt(2.0);
  for (const double t : {1.0, 1.5, 2.0}) {
    const auto world = world_transforms(scene, t);
    REQUIRE(world.size() == static_cast<std::size_t>(chains * links));
    const glm::dvec3 direction = t == 1.0 ? glm::dvec3(1, 0, 0) : t == 2.0 ? glm::dvec3(0, 1, 0) : glm::dvec3(h, h, 0);
    for (int c = 0; c < chains; ++c) {
      for (int m = 0; m < links; ++m) {
        INFO("t " << t << ", chain " << c << ", link " << m);
        check_near(apply(world[static_cast<std::size_t>(c * links + m)], {0, 0, 0}),
                   glm::dvec3(0, 0, c) + static_cast<double>(links - 1 - m) * direction, 1e-11);
      }
    }
  }
}

TEST_CASE("rotation and scale turn about the pivot, which position places", "[scene][hierarchy]") {
  // A bar whose pivot is its bottom end, standing at the origin, tipped 90 degrees about z.
  const Scene scene = scene_with_objects(R"(
      {"name": "bar", "shape": "box", "size": [0.2, 2, 0.2], "pivot": [0, -1, 0], "position": [0, 0, 0],
       "rotation": {"type": "hinge", "axis": [0, 0, 1], "angle": 90}, "scale": [1, 3, 1]})");
  const glm::dmat4 m = world_transforms(scene, 1)[0];
  check_near(apply(m, {0, -1, 0}), {0, 0, 0});  // the pivot stays put
  check_near(apply(m, {0, 1, 0}), {-6, 0, 0});  // the top end: 2 units * scale 3, tipped onto -x
}

TEST_CASE("channels following a named timing curve are retimed together", "[scene][timing]") {
  // Timing "slow" shows u = 1 + (t - 1) / 2: the channel reaches u = 3 at frame 5, not frame 3.
  const Scene scene = scene_with_objects(
      R"({"name": "b", "shape": "sphere",
          "position": {"knots": [[1, [0, 0, 0]], [3, [4, 0, 0]]], "interpolation": "linear", "timing": "slow"}})",
      R"("timings": {"slow": {"knots": [[1, 1], [5, 3]], "interpolation": "linear"}},)");
  CHECK(timing_parameter(scene, "slow", 5) == Approx(3));
  check_near(evaluate_point(scene, scene.objects[0].position, 5), {4, 0, 0});
  check_near(evaluate_point(scene, scene.objects[0].position, 3), {2, 0, 0});
}

TEST_CASE("colour channels are evaluated per frame", "[scene]") {
  const Scene scene = scene_with_objects(
      R"({"name": "b", "shape": "sphere", "color": {"knots": [[1, [1, 0, 0]], [3, [0, 0, 1]]], "interpolation": "linear"}})");
  const ScenePrototypes prototypes = build_prototypes(scene);
  const FrameDescription frame = describe_frame(scene, prototypes, 2, 0);
  REQUIRE(frame.instances.size() == 1);
  check_near(frame.instances[0].color, {0.5, 0, 0.5});
}

TEST_CASE("objects with the same shape share one prototype", "[scene]") {
  const Scene scene = scene_with_objects(R"(
      {"name": "a", "shape": "sphere", "radius": 0.5}, {"name": "b", "shape": "sphere", "radius": 0.5},
      {"name": "c", "shape": "sphere", "radius": 0.7}, {"name": "d", "shape": "box"})");
  const ScenePrototypes prototypes = build_prototypes(scene);
  CHECK(prototypes.prototypes.size() == 3);
  CHECK(prototypes.object_prototype[0] == prototypes.object_prototype[1]);
  CHECK(prototypes.object_prototype[0] != prototypes.object_prototype[2]);
}

TEST_CASE("motion blur carries the transform at the end of the shutter", "[scene]") {
  const Scene scene = scene_with_objects(
      R"({"name": "b", "shape": "sphere", "position": {"knots": [[1, [0, 0, 0]], [2, [1, 0, 0]]], "interpolation": "linear"}})");
  const FrameDescription frame = describe_frame(scene, build_prototypes(scene), 1, 0.5);
  check_near(apply(frame.instances[0].transform_open, {0, 0, 0}), {0, 0, 0});
  check_near(apply(frame.instances[0].transform_close, {0, 0, 0}), {0.5, 0, 0});
}

TEST_CASE("an object scaled to nothing is left out of that frame, not handed to Embree", "[scene]") {
  // The scale passes through 0 at frame 2: the transform is singular there.
  const Scene scene = scene_with_objects(
      R"({"name": "b", "shape": "sphere", "scale": {"knots": [[1, [1, 1, 1]], [2, [0, 0, 0]], [3, [1, 1, 1]]], "interpolation": "linear"}},
         {"name": "c", "shape": "box"})");
  const ScenePrototypes prototypes = build_prototypes(scene);
  CHECK(describe_frame(scene, prototypes, 1, 0).instances.size() == 2);
  CHECK(describe_frame(scene, prototypes, 2, 0).instances.size() == 1);
  CHECK(describe_frame(scene, prototypes, 3, 0).instances.size() == 2);
}
