// Pixel coverage against closed-form areas: what the renderer draws is where geometry says.
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "pace/trace/camera.h"
#include "pace/trace/renderer.h"
#include "pace/trace/shapes.h"
#include "prototype_scene.h"
#include "render_test_support.h"

using namespace pace::render;
using namespace pace::render::test;

namespace {

constexpr int width = 240;
constexpr int height = 160;
constexpr double view_height = 4;                         // world units
constexpr double pixels_per_unit = height / view_height;  // 40

FrameDescription top_view_frame(const Instance& instance) {
  FrameDescription frame;
  frame.camera = top_view(view_height);
  frame.lights = {ambient_light()};
  frame.instances = {instance};
  frame.background = {0, 0, 0};
  return frame;
}

}  // namespace

TEST_CASE("an orthographic sphere covers pi r^2 pixels centred on its projection", "[render]") {
  const double radius = 1.1;
  const glm::dvec3 centre{0.7, 0, -0.3};
  Renderer renderer({make_sphere(radius)}, {width, height, 1, 0, 0});
  const FrameDescription frame = top_view_frame(instance_at(0, centre));
  const Image image = renderer.render(frame);

  const Footprint covered = footprint(image, glm::vec3(0));
  const double expected_area = std::numbers::pi * std::pow(radius * pixels_per_unit, 2);
  CHECK(covered.area == Approx(expected_area).epsilon(0.02));
  const auto projected = Camera(frame.camera, width, height).project(centre);
  REQUIRE(projected.has_value());
  CHECK(std::abs(covered.centroid.x - projected->x) < 0.5);
  CHECK(std::abs(covered.centroid.y - projected->y) < 0.5);
}

TEST_CASE("ambient light alone shades flat: albedo x colour x intensity", "[render]") {
  Renderer renderer({make_sphere(1)}, {width, height, 1, 0, 0});
  FrameDescription frame = top_view_frame(instance_at(0, {0, 0, 0}, {0.5, 0.25, 1.0}));
  frame.lights[0].color = {1.0, 0.5, 0.2};
  frame.lights[0].intensity = 0.8;
  frame.background = {0.1, 0.2, 0.3};
  const Image image = renderer.render(frame);
  const glm::vec3 expected(0.5f * 1.0f * 0.8f, 0.25f * 0.5f * 0.8f, 1.0f * 0.2f * 0.8f);
  for (const glm::ivec2 pixel : {glm::ivec2{120, 80}, glm::ivec2{100, 70}, glm::ivec2{150, 95}}) {
    const glm::vec3 value = image.pixel(pixel.x, pixel.y);
    CHECK(value.r == Approx(expected.r));
    CHECK(value.g == Approx(expected.g));
    CHECK(value.b == Approx(expected.b));
  }
  const glm::vec3 corner = image.pixel(0, 0);
  CHECK(corner == glm::vec3(0.1f, 0.2f, 0.3f));
}

TEST_CASE("built-in shapes cover their closed-form areas from above", "[render][shapes]") {
  struct Row {
    const char* name;
    Prototype prototype;
    double area_world;  // seen from +y, world units squared
  };
  const Row table[] = {
      {"box 1.5 x 0.7 x 2", make_box({1.5, 0.7, 2.0}), 1.5 * 2.0},
      {"plane 3 x 1", make_plane({3.0, 1.0}), 3.0},
      {"cylinder r 1.2", make_cylinder(1.2, 2.0), std::numbers::pi * 1.2 * 1.2},
  };
  for (const Row& row : table) {
    INFO(row.name);
    Renderer renderer({row.prototype}, {width, height, 1, 0, 0});
    const Image image = renderer.render(top_view_frame(instance_at(0, {0, 0, 0})));
    const Footprint covered = footprint(image, glm::vec3(0));
    CHECK(covered.area == Approx(row.area_world * pixels_per_unit * pixels_per_unit).epsilon(0.02));
    CHECK(covered.centroid.x == Approx(width / 2.0).margin(0.5));
    CHECK(covered.centroid.y == Approx(height / 2.0).margin(0.5));
  }
}

TEST_CASE("instance transforms scale prototypes", "[render]") {
  Renderer renderer({make_sphere(0.5)}, {width, height, 1, 0, 0});
  Instance scaled = instance_at(0, {0, 0, 0});
  scaled.transform_open = glm::scale(glm::dmat4(1.0), glm::dvec3(2.0, 1.0, 1.0));  // ellipse 2 x 1 units
  scaled.transform_close = scaled.transform_open;
  const Footprint covered = footprint(renderer.render(top_view_frame(scaled)), glm::vec3(0));
  CHECK(covered.area == Approx(std::numbers::pi * 1.0 * 0.5 * pixels_per_unit * pixels_per_unit).epsilon(0.02));
  CHECK(covered.extent().x == Approx(2.0 * pixels_per_unit).margin(2));
  CHECK(covered.extent().y == Approx(1.0 * pixels_per_unit).margin(2));
}

TEST_CASE("the renderer rejects malformed prototypes, settings and instances", "[render]") {
  Prototype broken = make_box({1, 1, 1});
  broken.mesh.indices.back() = 999;
  CHECK_THROWS_WITH(Renderer({make_sphere(1), broken}, {}), Catch::Contains("prototype 1") && Catch::Contains("999"));
  Prototype empty;
  CHECK_THROWS_WITH(Renderer({empty}, {}), Catch::Contains("no triangles"));
  CHECK_THROWS_AS(Renderer({make_sphere(1)}, {0, 10, 1, 0, 0}), std::invalid_argument);
  CHECK_THROWS_AS(Renderer({make_sphere(1)}, {10, 10, 0, 0, 0}), std::invalid_argument);
  CHECK_THROWS_AS(Renderer({make_sphere(1)}, {10, 10, 1, -1, 0}), std::invalid_argument);

  Renderer renderer({make_sphere(1)}, {32, 32, 1, 0, 0});
  FrameDescription frame = top_view_frame(instance_at(3, {0, 0, 0}));
  CHECK_THROWS_WITH(renderer.render(frame), Catch::Contains("instance 0") && Catch::Contains("prototype 3"));
  frame.instances[0] = instance_at(0, {0, 0, 0});
  frame.instances[0].transform_open = glm::dmat4(0.0);
  CHECK_THROWS_WITH(renderer.render(frame), Catch::Contains("singular"));
}

TEST_CASE("shape constructors reject non-positive sizes", "[shapes]") {
  CHECK_THROWS_WITH(make_sphere(0), Catch::Contains("radius"));
  CHECK_THROWS_WITH(make_box({1, -1, 1}), Catch::Contains("size.y"));
  CHECK_THROWS_WITH(make_plane({1, NAN}), Catch::Contains("size.y"));
  CHECK_THROWS_WITH(make_cylinder(1, 0), Catch::Contains("height"));
}

TEST_CASE("flat meshes shade with their face normals; smooth ones interpolate", "[render][normals]") {
  CHECK_FALSE(needs_normal_interpolation(make_plane({2, 3})));
  CHECK_FALSE(needs_normal_interpolation(make_box({1, 2, 3})));
  CHECK_FALSE(needs_normal_interpolation(make_sphere(1)));     // Embree's own sphere
  CHECK(needs_normal_interpolation(make_cylinder(0.5, 1.2)));  // smooth sides
  Prototype flipped = make_plane({1, 1});
  for (glm::vec3& n : flipped.mesh.normals) n = -n;  // the other side: still the face normal
  CHECK_FALSE(needs_normal_interpolation(flipped));
  Prototype bent = make_plane({1, 1});
  bent.mesh.normals[0] = glm::normalize(glm::vec3(0.1f, 1.0f, 0.0f));
  CHECK(needs_normal_interpolation(bent));
  Prototype bare = make_plane({1, 1});
  bare.mesh.normals.clear();
  CHECK_FALSE(needs_normal_interpolation(bare));
}
