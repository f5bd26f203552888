// The same frame and settings give the same floats, whatever the thread count.
#include <catch2/catch.hpp>

#include "pace/trace/renderer.h"
#include "pace/world/shapes.h"
#include "render_test_support.h"

using namespace pace::image;
using namespace pace::world;
using namespace pace::trace;
using namespace pace::test;

namespace {

FrameDescription busy_frame() {
  FrameDescription frame;
  frame.camera.position = {3, 4, 7};
  frame.camera.look_at = {0, 0.5, 0};
  Light sun;
  sun.type = Light::Type::directional;
  sun.direction = {-1, -2, -0.5};
  Light bulb;
  bulb.type = Light::Type::point;
  bulb.position = {2, 3, 2};
  bulb.intensity = 5;
  frame.lights = {ambient_light(0.1), sun, bulb};
  Instance spinning = instance_at(2, {1.5, 0.5, 0}, {0.9, 0.2, 0.1});
  spinning.transform_close = glm::rotate(translation({1.5, 0.7, 0}), 0.4, glm::dvec3(0, 1, 0));
  frame.instances = {instance_at(0, {0, 0, 0}), instance_at(1, {0, 1, 0}, {0.1, 0.6, 0.9}), spinning,
                     instance_at(3, {-1.5, 0.6, 0.5})};
  frame.background = {0.05, 0.05, 0.1};
  return frame;
}

std::vector<Prototype> busy_prototypes() {
  return {make_plane({8, 8}), make_sphere(0.7), make_box({0.8, 0.8, 0.8}), make_cylinder(0.4, 1.2)};
}

}  // namespace

TEST_CASE("renders are identical with one thread and two", "[render][determinism]") {
  const RenderSettings one_thread{97, 61, 4, 1, 0.5};  // odd sizes: partial tiles and packets
  RenderSettings two_threads = one_thread;
  two_threads.threads = 2;
  const Image a = Renderer(busy_prototypes(), one_thread).render(busy_frame());
  const Image b = Renderer(busy_prototypes(), two_threads).render(busy_frame());
  REQUIRE(a.rgba.size() == b.rgba.size());
  CHECK(a.rgba == b.rgba);
  // Not a blank image: something was drawn and lit.
  const Footprint drawn = footprint(a, glm::vec3(0.05f, 0.05f, 0.1f));
  CHECK(drawn.area > 0.3 * 97 * 61);
}

TEST_CASE("rendering the same frame twice gives the same image", "[render][determinism]") {
  Renderer renderer(busy_prototypes(), {80, 48, 3, 0, 0.5});
  const Image first = renderer.render(busy_frame());
  FrameDescription other = busy_frame();
  other.instances[1].transform_open = translation({0.5, 1, 0});  // an intervening different frame
  other.instances[1].transform_close = other.instances[1].transform_open;
  other.instances.pop_back();
  const Image different = renderer.render(other);
  const Image again = renderer.render(busy_frame());
  CHECK(first.rgba == again.rgba);
  CHECK(first.rgba != different.rgba);
}
