// Motion blur stretches a moving object's footprint along its motion, by the distance travelled.
#include <catch2/catch.hpp>

#include <cmath>

#include "pace/trace/renderer.h"
#include "pace/world/shapes.h"
#include "render_test_support.h"

using namespace pace::image;
using namespace pace::world;
using namespace pace::trace;
using namespace pace::test;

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

TEST_CASE("a blurred pixel on the path is covered for the fraction of the shutter the sphere spends over it",
          "[render][motion_blur]") {
  // A small, finely sampled view of the path's centre: 8 x 4 pixels showing 0.032 x 0.016 units
  // (250 pixels per unit), 1024 samples per pixel, the shutter open for the whole move.
  const int samples = 1024;
  FrameDescription frame = moving_sphere();
  frame.camera = top_view(0.016);
  const Image image = Renderer({make_sphere(0.5)}, {8, 4, samples, 0, 1.0}).render(frame);
  // Pixel (4, 2) spans x, z in [0, 0.004). A sample there at (x, z) sees the sphere (centre
  // -1 + 2t at shutter time t) while |x - (-1 + 2t)| < w = sqrt(0.25 - z^2): for t in
  // ((x + 1 - w) / 2, (x + 1 + w) / 2). Every such interval contains the one common to all samples
  // and lies within their union:
  const double w_min = std::sqrt(0.25 - 0.004 * 0.004), w_max = 0.5;
  const double common = (1 + w_min) / 2 - (1.004 - w_min) / 2;  // 0.497984
  const double any = (1.004 + w_max) / 2 - (1 - w_max) / 2;     // 0.502
  // Each sample has a time stratum of its own (1/1024 of the shutter): the strata wholly inside the
  // common interval are seen, those outside the union are not. Albedo 0.8 under white ambient light.
  const double lowest = 0.8 * (std::floor(common * samples) - 1) / samples;
  const double highest = 0.8 * (std::ceil(any * samples) + 1) / samples;
  const float middle = image.pixel(4, 2).g;
  INFO("pixel " << middle << ", expected in [" << lowest << ", " << highest << "]");
  CHECK(middle >= lowest);
  CHECK(middle <= highest);
  CHECK(highest - lowest < 0.01);
}
