// Frames whose instances all sit untransformed are traced without an instance level
// (renderer/trace/src/still_layer.h). The reference is the instanced path, which the rest of
// trace_tests checks against closed forms: the same frame with one more instance, far out of
// sight and out of every shadow ray's way, has to be traced through instances, and must give the
// same pixels bit for bit.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "pace/trace/renderer.h"
#include "pace/world/camera.h"
#include "pace/world/shapes.h"
#include "render_test_support.h"

using namespace pace::image;
using namespace pace::world;
using namespace pace::trace;
using namespace pace::test;

namespace {

constexpr int direct_width = 96;
constexpr int direct_height = 64;

// A box whose own vertices sit beside the origin, so that untransformed it does not hide the sphere.
Prototype box_beside_origin() {
  Prototype box = make_box({0.6, 0.6, 0.6});
  for (glm::vec3& p : box.mesh.positions) p += glm::vec3(0.9f, 0.0f, 0.2f);
  return box;
}

FrameDescription lit_frame(std::vector<Instance> instances) {
  FrameDescription frame;
  frame.camera.position = {0.4, 1.6, 3.0};
  frame.camera.look_at = {0.3, 0, 0};
  frame.camera.fov_y_degrees = 50;
  Light sun;
  sun.type = Light::Type::directional;
  sun.direction = {-0.4, -1.0, -0.3};
  frame.lights = {ambient_light(0.2), sun};
  frame.background = {0.1, 0.2, 0.3};
  frame.instances = std::move(instances);
  return frame;
}

// Far behind the camera and away from the light: it changes no pixel, but makes the frame instanced.
Instance out_of_sight(std::uint32_t prototype) { return instance_at(prototype, {-500, -500, 500}); }

}  // namespace

TEST_CASE("untransformed instances give the instanced path's pixels bit for bit", "[render][direct]") {
  const std::vector<Prototype> prototypes = {make_sphere(0.5), box_beside_origin(), make_plane({4, 4}),
                                             make_sphere(0.1)};
  Renderer renderer(prototypes, {direct_width, direct_height, 4, 0, 0});
  const Instance sphere = instance_at(0, {0, 0, 0}, {0.9, 0.2, 0.1});
  const Instance box = instance_at(1, {0, 0, 0}, {0.1, 0.8, 0.3});
  const Instance floor = instance_at(2, {0, 0, 0}, {0.6, 0.6, 0.7});

  SECTION("one instance: its prototype's own scene") {
    const Image direct = renderer.render(lit_frame({box}));
    const Image instanced = renderer.render(lit_frame({box, out_of_sight(3)}));
    CHECK(footprint(direct, glm::vec3(0.1f, 0.2f, 0.3f)).area > 100);
    CHECK(direct.rgba == instanced.rgba);
  }
  SECTION("several instances: one scene of their geometries, each hit shaded as its own instance") {
    const Image direct = renderer.render(lit_frame({floor, sphere, box}));
    const Image instanced = renderer.render(lit_frame({floor, sphere, box, out_of_sight(3)}));
    const glm::dvec2 top = *Camera(lit_frame({}).camera, direct_width, direct_height).project({0, 0.45, 0});
    const glm::vec3 sphere_top = direct.pixel(static_cast<int>(top.x), static_cast<int>(top.y));
    CHECK(sphere_top.r > 2 * sphere_top.g);  // the sphere's red, not the box's green or the floor's grey
    CHECK(direct.rgba == instanced.rgba);
    // Back and forth: the instanced frame in between leaves the direct scene as it was.
    CHECK(renderer.render(lit_frame({floor, sphere, box})).rgba == direct.rgba);
  }
}

TEST_CASE("a spent image lends its memory to the next frame without showing through", "[render][direct]") {
  Renderer renderer({make_sphere(0.5)}, {direct_width, direct_height, 2, 0, 0});
  const FrameDescription frame = lit_frame({instance_at(0, {0, 0, 0})});
  const Image fresh = renderer.render(frame);
  Image spent = make_image(direct_width, direct_height);
  for (float& value : spent.rgba) value = std::numeric_limits<float>::quiet_NaN();
  const float* memory = spent.rgba.data();
  const Image reused = renderer.render(frame, nullptr, nullptr, std::move(spent));
  CHECK(reused.rgba.data() == memory);
  CHECK(reused.rgba == fresh.rgba);
  CHECK(renderer.render(frame, nullptr, nullptr, make_image(direct_width / 2, direct_height)).rgba ==
        fresh.rgba);  // wrong size: not used
}
