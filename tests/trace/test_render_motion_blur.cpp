// Motion blur stretches a moving object's footprint along its motion, by the distance travelled.
#include <catch2/catch.hpp>

#include "pace/trace/renderer.h"
#include "pace/trace/shapes.h"
#include "render_test_support.h"

using namespace pace::render;
using namespace pace::render::test;

namespace {

constexpr int width = 200;
constexpr int height = 100;
constexpr double pixels_per_unit = height / 4.0;

// A sphere of radius 0.5 moving from x = -1 to x = +1 during the shutter, seen from above.
FrameDescription moving_sphere() {
  FrameDescription frame;
  frame.camera = top_view(4.0);
  frame.lights = {ambient_light()};
  Instance ball = instance_at(0, {-1, 0, 0});
  ball.transform_close = translation({1, 0, 0});
  frame.instances = {ball};
  return frame;
}

}  // namespace

TEST_CASE("a moving sphere streaks along its motion when the shutter is open", "[render][motion_blur]") {
  const RenderSettings still{width, height, 16, 0, 0.0};
  RenderSettings blurred = still;
  blurred.shutter = 0.5;
  const Footprint sharp = footprint(Renderer({make_sphere(0.5)}, still).render(moving_sphere()), glm::vec3(0));
  const Footprint streak = footprint(Renderer({make_sphere(0.5)}, blurred).render(moving_sphere()), glm::vec3(0));

  // Without blur the sphere sits at transform_open: a disc one unit across.
  CHECK(sharp.extent().x == Approx(1.0 * pixels_per_unit).margin(2));
  CHECK(sharp.centroid.x == Approx(width / 2.0 - 1.0 * pixels_per_unit).margin(0.5));
  // With blur it sweeps 2 units: the footprint spans 3 units along x, still 1 unit along y.
  CHECK(streak.extent().x == Approx(3.0 * pixels_per_unit).margin(3));
  CHECK(streak.extent().y == Approx(1.0 * pixels_per_unit).margin(2));
  CHECK(streak.centroid.x == Approx(width / 2.0).margin(1.0));
}

TEST_CASE("a blurred streak is partly transparent where the sphere spent part of the shutter",
          "[render][motion_blur]") {
  const Image image = Renderer({make_sphere(0.5)}, {width, height, 64, 0, 1.0}).render(moving_sphere());
  // The centre of the path (x = 0) is covered while the centre is within 0.5 of it: half the
  // shutter, so about half the albedo 0.8 on average over the samples.
  const float middle = image.pixel(width / 2, height / 2).g;
  CHECK(middle == Approx(0.4).margin(0.1));
}
