// Successive frames through one Renderer: only instances change, and the image follows them.
#include <catch2/catch.hpp>

#include "pace/trace/renderer.h"
#include "pace/world/camera.h"
#include "pace/world/shapes.h"
#include "render_test_support.h"

using namespace pace::image;
using namespace pace::world;
using namespace pace::trace;
using namespace pace::test;

namespace {

constexpr int width = 120;
constexpr int height = 80;

FrameDescription frame_with(std::vector<Instance> instances) {
  FrameDescription frame;
  frame.camera = top_view(4.0);
  frame.lights = {ambient_light()};
  frame.instances = std::move(instances);
  return frame;
}

glm::dvec2 projected(const FrameDescription& frame, glm::dvec3 world) {
  return *Camera(frame.camera, width, height).project(world);
}

}  // namespace

TEST_CASE("an instance moved between frames is drawn at its new place", "[render][frames]") {
  Renderer renderer({make_sphere(0.4), make_box({0.5, 0.5, 0.5})}, {width, height, 1, 0, 0});
  const FrameDescription first = frame_with({instance_at(0, {-1, 0, 0})});
  const FrameDescription second = frame_with({instance_at(0, {1.2, 0, 0.5})});
  const Footprint a = footprint(renderer.render(first), glm::vec3(0));
  const Footprint b = footprint(renderer.render(second), glm::vec3(0));
  CHECK(a.centroid.x == Approx(projected(first, {-1, 0, 0}).x).margin(0.5));
  CHECK(b.centroid.x == Approx(projected(second, {1.2, 0, 0.5}).x).margin(0.5));
  CHECK(b.centroid.y == Approx(projected(second, {1.2, 0, 0.5}).y).margin(0.5));
  CHECK(b.area == Approx(a.area).epsilon(0.03));  // same sphere, same size
}

TEST_CASE("instances can be added, removed, recoloured and switch prototypes between frames", "[render][frames]") {
  Renderer renderer({make_sphere(0.4), make_box({0.5, 0.5, 0.5})}, {width, height, 1, 0, 0});
  const Instance left = instance_at(0, {-1, 0, 0}, {1, 0, 0});
  const Instance right = instance_at(1, {1, 0, 0}, {0, 1, 0});
  const Image both = renderer.render(frame_with({left, right}));
  const glm::dvec2 left_pixel = projected(frame_with({}), {-1, 0, 0});
  const glm::dvec2 right_pixel = projected(frame_with({}), {1, 0, 0});
  CHECK(both.pixel(int(left_pixel.x), int(left_pixel.y)) == glm::vec3(1, 0, 0));
  CHECK(both.pixel(int(right_pixel.x), int(right_pixel.y)) == glm::vec3(0, 1, 0));

  const Image one = renderer.render(frame_with({left}));
  CHECK(one.pixel(int(right_pixel.x), int(right_pixel.y)) == glm::vec3(0));  // removed

  Instance recoloured = left;
  recoloured.color = {0, 0, 1};
  const Image blue = renderer.render(frame_with({recoloured}));  // same placement, new colour
  CHECK(blue.pixel(int(left_pixel.x), int(left_pixel.y)) == glm::vec3(0, 0, 1));

  Instance now_a_box = left;
  now_a_box.prototype = 1;
  const Footprint box = footprint(renderer.render(frame_with({now_a_box})), glm::vec3(0));
  CHECK(box.area == Approx(0.25 * 20 * 20).epsilon(0.05));  // 0.5 x 0.5 units at 20 px per unit

  const Image empty = renderer.render(frame_with({}));
  CHECK(footprint(empty, glm::vec3(0)).area == 0);
}

TEST_CASE("a renderer without prototypes draws the background", "[render][frames]") {
  Renderer renderer({}, {width, height, 2, 0, 0});
  FrameDescription frame = frame_with({});
  frame.background = {0.25, 0.5, 0.75};
  const Image image = renderer.render(frame);
  CHECK(footprint(image, glm::vec3(0.25f, 0.5f, 0.75f)).area == 0);
}
