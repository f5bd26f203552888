// Scene files rendered end to end: pixels land where the anim library says they must.
#include <catch2/catch.hpp>

#include <cmath>

#include "pace/scene/scene_evaluator.h"
#include "pace/scene/scene_loader.h"
#include "pace/trace/renderer.h"
#include "pace/world/camera.h"
#include "render_test_support.h"

using namespace pace::image;
using namespace pace::world;
using namespace pace::trace;
using namespace pace::scene;

namespace {

const std::string scenes_dir = PACE_SOURCE_DIR "/scenes/";

Image render_scene_frame(const Scene& scene, double frame) {
  ScenePrototypes prototypes = build_prototypes(scene);
  RenderSettings settings;
  settings.width = scene.image.width;
  settings.height = scene.image.height;
  settings.samples = scene.image.samples;
  Renderer renderer(std::move(prototypes.prototypes), settings);
  return renderer.render(describe_frame(scene, prototypes, frame, 0));
}

}  // namespace

TEST_CASE("in the orthographic contract scene the ball covers pi r^2 where anim puts it", "[scene][render]") {
  const Scene scene = load_scene(scenes_dir + "ball_parametric_top.json");
  const double radius = scene.objects[0].shape.radius;
  const double pixels_per_unit = scene.image.height / scene.camera.view_height;
  const double expected_area = M_PI * std::pow(radius * pixels_per_unit, 2);
  for (const int frame : {1, 7, 13, 19, 25}) {
    INFO("frame " << frame);
    const Image image = render_scene_frame(scene, frame);
    const pace::test::Footprint ball = pace::test::footprint(image, glm::vec3(0));
    CHECK(std::abs(ball.area - expected_area) <= 0.02 * expected_area);

    // Where the anim library puts the ball at this frame, through the scene's camera.
    const glm::dvec3 centre = evaluate_point(scene, scene.objects[0].position, frame);
    const Camera camera(camera_pose(scene, frame), scene.image.width, scene.image.height);
    const auto expected = camera.project(centre);
    REQUIRE(expected);
    CHECK(std::abs(ball.centroid.x - expected->x) <= 0.5);
    CHECK(std::abs(ball.centroid.y - expected->y) <= 0.5);
  }
}

TEST_CASE("the ball of the orthographic contract scene starts and ends on the path's end points", "[scene][render]") {
  const Scene scene = load_scene(scenes_dir + "ball_parametric_top.json");
  const double tolerance = 1e-9;
  CHECK(glm::length(evaluate_point(scene, scene.objects[0].position, 1) - glm::dvec3(-5, 0, 0)) <= tolerance);
  CHECK(glm::length(evaluate_point(scene, scene.objects[0].position, 25) - glm::dvec3(5, 0, 0)) <= tolerance);
}

TEST_CASE("a jointed arm's forearm follows the upper arm's rotation in the preview", "[scene][render][hierarchy]") {
  const Scene scene = load_scene(scenes_dir + "preview.json");
  std::size_t upper = 0, forearm = 0;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].name == "upper_arm") upper = i;
    if (scene.objects[i].name == "forearm") forearm = i;
  }
  for (const double t : {1.0, 10.0, 24.0, 40.0}) {
    const auto world = world_transforms(scene, t);
    // The forearm's pivot (its bottom) is the upper arm's top end, wherever the shoulder turns.
    const glm::dvec3 upper_top = glm::dvec3(world[upper] * glm::dvec4(0, 0.8, 0, 1));
    const glm::dvec3 forearm_bottom = glm::dvec3(world[forearm] * glm::dvec4(0, -0.6, 0, 1));
    CHECK(glm::length(upper_top - forearm_bottom) <= 1e-12);
  }
}
