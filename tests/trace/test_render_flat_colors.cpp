// Flat colours (FrameDescription::flat_colors, `pace render --shading speed`): each instance drawn in
// its colour whatever the lights and materials — a red emissive material under a yellow directional
// light and a blue ambient one still shows exactly the colour given — and a list that does not
// match the instances refused.
#include <stdexcept>

#include <catch2/catch.hpp>

#include "pace/trace/renderer.h"
#include "pace/world/shapes.h"
#include "render_test_support.h"

using namespace pace::world;
using namespace pace::trace;
using namespace pace::test;

TEST_CASE("flat colours replace lights and materials, exactly", "[render][flat]") {
  Prototype lit_ball = make_sphere(1.0);
  Material glowing;
  glowing.base_color = {1.0f, 0.0f, 0.0f, 1.0f};
  glowing.emissive = {0.3f, 0.3f, 0.0f};
  lit_ball.materials = {glowing};
  FrameDescription frame;
  frame.camera = top_view(8.0);  // 8 units over 32 pixels: 4 pixels a unit, image x = 4 (x + 4)
  Light sun;
  sun.type = Light::Type::directional;
  sun.color = {1.0, 1.0, 0.2};
  sun.intensity = 3.0;
  frame.lights = {ambient_light(0.5), sun};
  frame.lights[0].color = {0.1, 0.1, 1.0};
  frame.instances = {instance_at(0, {-2, 0, 0}), instance_at(1, {2, 0, 0}, {0.9, 0.1, 0.1})};
  frame.flat_colors = {{0.25f, 0.5f, 0.125f}, {0.0625f, 0.75f, 1.0f}};
  Renderer renderer({lit_ball, make_sphere(1.0)}, {32, 32, 1, 0, 0});
  const pace::image::Image image = renderer.render(frame);
  CHECK(image.pixel(8, 16) == glm::vec3(0.25f, 0.5f, 0.125f));
  CHECK(image.pixel(24, 16) == glm::vec3(0.0625f, 0.75f, 1.0f));
  CHECK(image.alpha(8, 16) == 1.0f);
  CHECK(image.alpha(16, 2) == 0.0f);

  frame.flat_colors.pop_back();
  CHECK_THROWS_AS(renderer.render(frame), std::invalid_argument);
}
