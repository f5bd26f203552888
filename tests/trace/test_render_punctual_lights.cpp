// Spot lights and the range window of KHR_lights_punctual, and the camera's near clip, against
// values worked out by hand from the extension's formulas.
#include <cmath>
#include <numbers>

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

constexpr int side = 101;  // pixels; the top view shows 10 x 10 world units
constexpr double albedo = 0.5;

// A floor (y = 0) seen from straight above, lit by `light` alone.
Image lit_floor(const Light& light) {
  Renderer renderer({make_plane({20, 20})}, {side, side, 1, 1, 0});
  FrameDescription frame;
  frame.camera = top_view(10);
  frame.instances = {instance_at(0, {0, 0, 0}, glm::dvec3(albedo))};
  frame.lights = {light};
  return renderer.render(frame);
}

// The floor's value at world (x, 0, 0): pixel column 50.5 + 10.1 x, row 50.
float floor_at(const Image& image, double x) {
  const auto p = Camera(top_view(10), side, side).project({x, 0, 0});
  REQUIRE(p.has_value());
  return image.pixel(static_cast<int>(std::floor(p->x)), static_cast<int>(std::floor(p->y))).r;
}

// The pixel centre nearest world x on the row z = 0, as world x (so expected values use the
// position actually shaded).
double sampled_x(double x) {
  const double pixels_per_unit = side / 10.0;
  return (std::floor(side / 2.0 + x * pixels_per_unit) + 0.5 - side / 2.0) / pixels_per_unit;
}

}  // namespace

TEST_CASE("a spot light: full inside the inner cone, KHR's smooth fall-off, nothing outside", "[render][light]") {
  // 2 units above the floor pointing down, intensity 4, cones 20° and 40°. A floor point at
  // horizontal distance r gets albedo · I · cos θ / d² · attenuation, with d² = 4 + r²,
  // cos θ = 2 / d, and attenuation = clamp((cos θ − cos 40°) / (cos 20° − cos 40°), 0, 1)².
  Light spot;
  spot.type = Light::Type::spot;
  spot.position = {0, 2, 0};
  spot.direction = {0, -5, 0};
  spot.intensity = 4;
  spot.inner_cone_degrees = 20;
  spot.outer_cone_degrees = 40;
  const Image image = lit_floor(spot);
  const double cos_inner = std::cos(20 * std::numbers::pi / 180), cos_outer = std::cos(40 * std::numbers::pi / 180);
  for (const double r : {0.0, 0.4, 1.0, 1.3, 1.6, 3.0}) {
    const double x = sampled_x(r);
    const double d2 = 4 + x * x;
    const double cosine = 2 / std::sqrt(d2);
    const double cone = std::clamp((cosine - cos_outer) / (cos_inner - cos_outer), 0.0, 1.0);
    INFO("r = " << x << ", angle " << std::acos(cosine) * 180 / std::numbers::pi << " degrees");
    CHECK(floor_at(image, r) == Approx(albedo * 4 * cosine / d2 * cone * cone).margin(2e-6));
  }
  CHECK(floor_at(image, 3.0) == 0.0f);  // 56° off the axis: outside the outer cone
}

TEST_CASE("a point light's range fades it by max(0, 1 - (d/range)^4) and ends it", "[render][light]") {
  Light point;
  point.type = Light::Type::point;
  point.position = {0, 2, 0};
  point.intensity = 3;
  point.range = 3;
  const Image image = lit_floor(point);
  for (const double r : {0.0, 1.0, 2.0}) {
    const double x = sampled_x(r);
    const double d2 = 4 + x * x;
    const double window = std::max(0.0, 1 - d2 * d2 / 81);
    CHECK(floor_at(image, r) == Approx(albedo * 3 * (2 / std::sqrt(d2)) / d2 * window).margin(2e-6));
  }
  CHECK(floor_at(image, 2.5) == 0.0f);  // d = √10.25 > 3
}

TEST_CASE("bad spot lights and ranges are refused", "[render][light]") {
  Renderer renderer({make_plane({2, 2})}, {8, 8, 1, 1, 0});
  FrameDescription frame;
  frame.instances = {instance_at(0, {0, 0, 0})};
  Light spot;
  spot.type = Light::Type::spot;
  spot.inner_cone_degrees = 30;
  spot.outer_cone_degrees = 30;
  frame.lights = {spot};
  CHECK_THROWS_WITH(renderer.render(frame), Catch::Contains("0 <= inner < outer <= 90"));
  Light point;
  point.type = Light::Type::point;
  point.range = -1;
  frame.lights = {point};
  CHECK_THROWS_WITH(renderer.render(frame), Catch::Contains("range -1 must be finite and >= 0"));
}

TEST_CASE("rays start on the near plane", "[camera]") {
  CameraPose pose;
  pose.position = {0, 0, 0};
  pose.look_at = {0, 0, -1};
  pose.fov_y_degrees = 90;
  pose.near_clip = 2;
  const Camera camera(pose, 200, 200);
  // Centre: 2 along the axis. Top-left corner: the direction (-1, 1, -1)/√3 reaches depth 2 at
  // (-2, 2, -2).
  const Ray centre = camera.ray(100, 100);
  CHECK(glm::length(centre.origin - glm::dvec3(0, 0, -2)) < 1e-12);
  const Ray corner = camera.ray(0, 0);
  CHECK(glm::length(corner.origin - glm::dvec3(-2, 2, -2)) < 1e-12);
  pose.projection = CameraPose::Projection::orthographic;
  pose.view_height = 4;
  const Ray flat = Camera(pose, 200, 200).ray(0, 0);
  CHECK(glm::length(flat.origin - glm::dvec3(-2, 2, -2)) < 1e-12);
  pose.near_clip = -1;
  CHECK_THROWS_AS(Camera(pose, 10, 10), std::invalid_argument);
}

TEST_CASE("what lies before the near plane is not seen", "[render][camera]") {
  // A sphere 1 unit in front of the camera hides the one 5 units away, unless the near plane at 3
  // cuts it away.
  Renderer renderer({make_sphere(0.5)}, {32, 32, 1, 1, 0});
  FrameDescription frame;
  frame.camera.position = {0, 0, 0};
  frame.camera.look_at = {0, 0, -1};
  frame.lights = {ambient_light()};
  frame.instances = {instance_at(0, {0, 0, -1}, {1, 0, 0}), instance_at(0, {0, 0, -5}, {0, 1, 0})};
  CHECK(renderer.render(frame).pixel(16, 16) == glm::vec3(1, 0, 0));
  frame.camera.near_clip = 3;
  CHECK(renderer.render(frame).pixel(16, 16) == glm::vec3(0, 1, 0));
}
