// Lambert shading and hard shadows against hand-derived values.
#include <cmath>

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

constexpr int width = 160;
constexpr int height = 120;
const glm::dvec3 albedo{0.6, 0.5, 0.4};
const glm::dvec3 background{0.2, 0.3, 0.9};

// A 20 x 20 floor at y = 0 and a unit sphere floating at (0, 2, 0), seen from above and in front.
FrameDescription sphere_over_floor(const Light& light) {
  FrameDescription frame;
  frame.camera.position = {0, 4, 8};
  frame.camera.look_at = {0, 0, 0};
  frame.camera.fov_y_degrees = 60;
  frame.instances = {instance_at(0, {0, 0, 0}, albedo), instance_at(1, {0, 2, 0}, albedo)};
  frame.lights = {light};
  frame.background = background;
  return frame;
}

glm::ivec2 pixel_of(const FrameDescription& frame, glm::dvec3 world) {
  const auto p = Camera(frame.camera, width, height).project(world);
  REQUIRE(p.has_value());
  return {static_cast<int>(std::floor(p->x)), static_cast<int>(std::floor(p->y))};
}

void check_color(glm::vec3 actual, glm::dvec3 expected) {
  CHECK(actual.r == Approx(expected.r).epsilon(1e-4));
  CHECK(actual.g == Approx(expected.g).epsilon(1e-4));
  CHECK(actual.b == Approx(expected.b).epsilon(1e-4));
}

}  // namespace

TEST_CASE("a directional light straight down shadows the floor under the sphere only", "[render][shadow]") {
  Light sun;
  sun.type = Light::Type::directional;
  sun.direction = {0, -3, 0};  // need not be unit
  sun.intensity = 1.5;
  Renderer renderer({make_plane({20, 20}), make_sphere(1)}, {width, height, 1, 0, 0});
  const FrameDescription frame = sphere_over_floor(sun);
  FrameStats stats;
  const Image image = renderer.render(frame, &stats);

  // The umbra is the unit disc around the origin; the camera sees the origin past the sphere.
  const glm::ivec2 under = pixel_of(frame, {0.2, 0, 0.3});
  check_color(image.pixel(under.x, under.y), glm::dvec3(0));
  // Far from the sphere the floor faces the light: albedo x intensity x cos 0.
  const glm::ivec2 lit = pixel_of(frame, {4, 0, 1});
  check_color(image.pixel(lit.x, lit.y), albedo * 1.5);
  // The sphere's top faces the light; the camera sees it near (0, 2.9, 0.4).
  const glm::ivec2 top = pixel_of(frame, {0, 3, 0});
  CHECK(image.pixel(top.x, top.y + 2).g > 0.0f);
  CHECK(stats.primary_rays == static_cast<std::uint64_t>(width * height));
  CHECK(stats.shadow_rays > 0);
  CHECK(stats.shadow_rays < stats.primary_rays);  // only lit-facing hits trace shadow rays
  CHECK(stats.rays == stats.primary_rays + stats.shadow_rays);
}

TEST_CASE("a point light falls off with the inverse square and casts a shadow", "[render][shadow]") {
  Light bulb;
  bulb.type = Light::Type::point;
  bulb.position = {0, 6, 0};
  bulb.intensity = 40;
  bulb.color = {1, 0.5, 1};
  Renderer renderer({make_plane({20, 20}), make_sphere(1)}, {width, height, 1, 0, 0});
  const FrameDescription frame = sphere_over_floor(bulb);
  const Image image = renderer.render(frame);

  const glm::ivec2 under = pixel_of(frame, {0.1, 0, 0.2});
  check_color(image.pixel(under.x, under.y), glm::dvec3(0));
  // At floor point q the value is albedo * colour * I * cos / d^2 with cos = 6 / d. The pixel
  // centre's own floor point is found by intersecting its ray with y = 0.
  const glm::ivec2 lit = pixel_of(frame, {3.5, 0, 1});
  const Ray ray = Camera(frame.camera, width, height).ray(lit.x + 0.5, lit.y + 0.5);
  const glm::dvec3 q = ray.origin + (-ray.origin.y / ray.direction.y) * ray.direction;
  const double squared = glm::dot(bulb.position - q, bulb.position - q);
  const double cosine = 6.0 / std::sqrt(squared);
  check_color(image.pixel(lit.x, lit.y), albedo * bulb.color * (40.0 * cosine / squared));
}

TEST_CASE("misses show the frame's background", "[render]") {
  Renderer renderer({make_plane({20, 20}), make_sphere(1)}, {width, height, 1, 0, 0});
  const Image image = renderer.render(sphere_over_floor(ambient_light()));
  check_color(image.pixel(width / 2, 0), background);  // above the horizon of a 20 x 20 floor
}

TEST_CASE("normals of a non-uniformly scaled sphere follow the ellipsoid", "[render][shading]") {
  // Sphere of radius 1 scaled by (2, 1, 1): the ellipsoid x^2/4 + y^2 + z^2 = 1, whose normal at
  // (x, y, z) is proportional to (x/4, y, z). Under a light straight down the Lambert factor is
  // y / |(x/4, y, z)|. Seen from above with an orthographic camera, pixel centres map to (x, z).
  Light sun;
  sun.type = Light::Type::directional;
  sun.direction = {0, -1, 0};
  FrameDescription frame;
  frame.camera = top_view(4.0);
  frame.lights = {sun};
  Instance ellipsoid = instance_at(0, {0, 0, 0}, {1, 1, 1});
  ellipsoid.transform_open = glm::scale(glm::dmat4(1.0), glm::dvec3(2, 1, 1));
  ellipsoid.transform_close = ellipsoid.transform_open;
  frame.instances = {ellipsoid};
  constexpr int size = 200;  // 50 pixels per unit
  const Image image = Renderer({make_sphere(1)}, {size, size, 1, 0, 0}).render(frame);
  const Camera camera(frame.camera, size, size);
  for (const glm::ivec2 pixel :
       {glm::ivec2{150, 100}, glm::ivec2{160, 80}, glm::ivec2{40, 120}, glm::ivec2{130, 130}}) {
    const Ray ray = camera.ray(pixel.x + 0.5, pixel.y + 0.5);
    const double x = ray.origin.x;
    const double z = ray.origin.z;
    const double y = std::sqrt(1 - x * x / 4 - z * z);
    const double expected = y / glm::length(glm::dvec3(x / 4, y, z));
    INFO("pixel " << pixel.x << ", " << pixel.y << " at x " << x << ", z " << z);
    CHECK(image.pixel(pixel.x, pixel.y).r == Approx(expected).epsilon(1e-3));
  }
}
