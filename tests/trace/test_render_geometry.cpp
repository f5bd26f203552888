// Pixel coverage against closed-form shapes: at one sample per pixel (the pixel centre), a shape
// seen from above covers exactly the pixels whose centres lie inside its outline, counted here.
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "pace/trace/renderer.h"
#include "pace/world/shapes.h"
#include "prototype_scene.h"
#include "render_test_support.h"

using namespace pace::image;
using namespace pace::world;
using namespace pace::trace;
using namespace pace::test;

namespace {

constexpr int width = 240;
constexpr int height = 160;
constexpr double view_height = 4;                         // world units
constexpr double pixels_per_unit = height / view_height;  // 40

// The footprint of an outline at one sample per pixel: every pixel whose centre (i + 0.5, j + 0.5)
// is inside, with `inside` taking world x and z (the top view maps pixel x to world x and pixel y
// to world z, 40 pixels per unit, the image centre at the origin).
Footprint centres_inside(const std::function<bool(double x, double z)>& inside) {
  return footprint_where(width, height, [&](int i, int j) {
    return inside((i + 0.5 - width / 2.0) / pixels_per_unit, (j + 0.5 - height / 2.0) / pixels_per_unit);
  });
}

void check_same_footprint(const Footprint& covered, const Footprint& expected) {
  CHECK(covered.area == expected.area);
  CHECK(covered.min == expected.min);
  CHECK(covered.max == expected.max);
  CHECK(covered.centroid.x == Approx(expected.centroid.x).margin(1e-9));
  CHECK(covered.centroid.y == Approx(expected.centroid.y).margin(1e-9));
}

FrameDescription top_view_frame(const Instance& instance) {
  FrameDescription frame;
  frame.camera = top_view(view_height);
  frame.lights = {ambient_light()};
  frame.instances = {instance};
  frame.background = {0, 0, 0};
  return frame;
}

}  // namespace

TEST_CASE("an orthographic sphere covers exactly the pixel centres inside its disc", "[render]") {
  const double radius = 1.1;
  const glm::dvec3 centre{0.7, 0, -0.3};
  Renderer renderer({make_sphere(radius)}, {width, height, 1, 0, 0});
  const FrameDescription frame = top_view_frame(instance_at(0, centre));
  const Footprint covered = footprint(renderer.render(frame), glm::vec3(0));
  // In pixels the disc is centred on (148, 68) with radius 44: squared distances of pixel centres
  // from it are whole numbers plus 0.5, never 44^2, so no centre is on the outline.
  const Footprint expected = centres_inside([&](double x, double z) {
    return (x - centre.x) * (x - centre.x) + (z - centre.z) * (z - centre.z) < radius * radius;
  });
  CHECK(expected.area == Approx(std::numbers::pi * 44 * 44).epsilon(0.01));  // the helper is sane
  check_same_footprint(covered, expected);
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

TEST_CASE("boxes and planes cover exactly the pixel centres inside their rectangles", "[render][shapes]") {
  struct Row {
    const char* name;
    Prototype prototype;
    glm::dvec3 position;
    double half_x, half_z;  // the outline seen from +y, world units
  };
  // The box's edges fall on pixel edges (60 x 80 pixels: 4800 centres). The plane is moved a
  // quarter pixel along x so that no pixel centre lies on the diagonal between its two triangles.
  const Row table[] = {
      {"box 1.5 x 0.7 x 2", make_box({1.5, 0.7, 2.0}), {0, 0, 0}, 0.75, 1.0},
      {"plane 3 x 1", make_plane({3.0, 1.0}), {0.25 / pixels_per_unit, 0, 0}, 1.5, 0.5},
  };
  for (const Row& row : table) {
    INFO(row.name);
    Renderer renderer({row.prototype}, {width, height, 1, 0, 0});
    const Footprint covered = footprint(renderer.render(top_view_frame(instance_at(0, row.position))), glm::vec3(0));
    const Footprint expected = centres_inside([&](double x, double z) {
      return std::abs(x - row.position.x) < row.half_x && std::abs(z - row.position.z) < row.half_z;
    });
    CHECK(expected.area == 4800);
    check_same_footprint(covered, expected);
  }
}

TEST_CASE("a cylinder from above covers the pixel centres between its inscribed and outer circle", "[render][shapes]") {
  // Its cap is a polygon inscribed in the circle of radius r (48 pixels): every centre within the
  // polygon's inner radius r cos(pi / n) is covered and none beyond r. Previews need n >= 64,
  // so the band between r cos(pi / 64) and r holds a few pixels of the 7238 covered.
  const double r = 1.2;
  Renderer renderer({make_cylinder(r, 2.0)}, {width, height, 1, 0, 0});
  const Footprint covered = footprint(renderer.render(top_view_frame(instance_at(0, {0, 0, 0}))), glm::vec3(0));
  const auto disc = [](double radius) {
    return centres_inside([radius](double x, double z) { return x * x + z * z < radius * radius; });
  };
  const Footprint inner = disc(r * std::cos(std::numbers::pi / 64)), outer = disc(r);
  CHECK(covered.area >= inner.area);
  CHECK(covered.area <= outer.area);
  CHECK(outer.area - inner.area < 40);
  CHECK(covered.centroid.x == Approx(width / 2.0).margin(0.05));
  CHECK(covered.centroid.y == Approx(height / 2.0).margin(0.05));
}

TEST_CASE("instance transforms scale prototypes", "[render]") {
  Renderer renderer({make_sphere(0.5)}, {width, height, 1, 0, 0});
  Instance scaled = instance_at(0, {0, 0, 0});
  scaled.transform_open = glm::scale(glm::dmat4(1.0), glm::dvec3(2.0, 1.0, 1.0));  // ellipse 2 x 1 units
  scaled.transform_close = scaled.transform_open;
  const Footprint covered = footprint(renderer.render(top_view_frame(scaled)), glm::vec3(0));
  // An ellipse with semi-axes 1 and 0.5 (40 and 20 pixels): dx^2 + 4 dy^2 at pixel centres is a
  // whole number plus 1.25, never 1600, so no centre is on the outline.
  check_same_footprint(covered, centres_inside([](double x, double z) { return x * x + 4 * z * z < 1.0; }));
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
  frame.instances[0].transform_open = translation({2 * max_transform_entry, 0, 0});
  CHECK_THROWS_WITH(renderer.render(frame), Catch::Contains("too large"));
}

TEST_CASE("renderable transforms: finite, within float range, not collapsed", "[render]") {
  CHECK(is_renderable_transform(glm::dmat4(1.0)));
  // Uniform scale s has determinant s^3: 1e-9 gives 1e-27 (kept), 1e-11 gives 1e-33 (collapsed).
  CHECK(is_renderable_transform(glm::scale(glm::dmat4(1.0), glm::dvec3(1e-9))));
  CHECK_FALSE(is_renderable_transform(glm::scale(glm::dmat4(1.0), glm::dvec3(1e-11))));
  CHECK_FALSE(is_renderable_transform(glm::scale(glm::dmat4(1.0), glm::dvec3(1, 0, 1))));
  CHECK(is_renderable_transform(translation({max_transform_entry, 0, 0})));
  CHECK_FALSE(is_renderable_transform(translation({2 * max_transform_entry, 0, 0})));
  glm::dmat4 not_finite(1.0);
  not_finite[3][1] = NAN;
  CHECK_FALSE(is_renderable_transform(not_finite));
}

TEST_CASE("shape constructors reject non-positive sizes", "[shapes]") {
  CHECK_THROWS_WITH(make_sphere(0), Catch::Contains("radius"));
  CHECK_THROWS_WITH(make_box({1, -1, 1}), Catch::Contains("size.y"));
  CHECK_THROWS_WITH(make_plane({1, NAN}), Catch::Contains("size.y"));
  CHECK_THROWS_WITH(make_cylinder(1, 0), Catch::Contains("height"));
}

TEST_CASE("flat meshes shade with their face normals, smooth ones interpolate", "[render][normals]") {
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
