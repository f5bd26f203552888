#include <cmath>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "pace/world/camera.h"

using pace::world::Camera;
using pace::world::CameraPose;

namespace {

CameraPose perspective_pose() {
  CameraPose pose;
  pose.position = {1, 2, 6};
  pose.look_at = {0.5, 0, 0};
  pose.up = {0, 1, 0};
  pose.fov_y_degrees = 50;
  return pose;
}

// The same pose, orthographic, 7 units high.
CameraPose orthographic_pose() {
  CameraPose pose = perspective_pose();
  pose.projection = CameraPose::Projection::orthographic;
  pose.view_height = 7;
  return pose;
}

}  // namespace

TEST_CASE("the image centre ray of a perspective camera points at look_at", "[camera]") {
  const CameraPose pose = perspective_pose();
  const Camera camera(pose, 320, 200);
  const auto ray = camera.ray(160, 100);
  const glm::dvec3 expected = glm::normalize(pose.look_at - pose.position);
  CHECK(ray.origin.x == Approx(pose.position.x));
  CHECK(ray.direction.x == Approx(expected.x).margin(1e-12));
  CHECK(ray.direction.y == Approx(expected.y).margin(1e-12));
  CHECK(ray.direction.z == Approx(expected.z).margin(1e-12));
}

TEST_CASE("the top edge of a perspective image is half the field of view above the axis", "[camera]") {
  CameraPose pose;
  pose.position = {0, 0, 0};
  pose.look_at = {0, 0, -1};
  pose.fov_y_degrees = 60;
  const Camera camera(pose, 400, 300);
  const auto top = camera.ray(200, 0);
  // Elevation of the top-centre ray: atan(y / -z) = 30 degrees by construction.
  CHECK(std::atan2(top.direction.y, -top.direction.z) == Approx(M_PI / 6).margin(1e-12));
  const auto right = camera.ray(400, 150);
  // Horizontal half angle: atan(aspect * tan(30 deg)).
  CHECK(std::atan2(right.direction.x, -right.direction.z) == Approx(std::atan(4.0 / 3.0 * std::tan(M_PI / 6))));
}

TEST_CASE("project inverts ray for both projections", "[camera]") {
  for (const CameraPose& pose : {perspective_pose(), orthographic_pose()}) {
    const Camera camera(pose, 640, 360);
    for (const glm::dvec2 pixel : {glm::dvec2{0.5, 0.5}, glm::dvec2{320, 180}, glm::dvec2{600.25, 17.75}}) {
      const auto ray = camera.ray(pixel.x, pixel.y);
      const auto projected = camera.project(ray.origin + 3.7 * ray.direction);
      REQUIRE(projected.has_value());
      CHECK(projected->x == Approx(pixel.x).margin(1e-9));
      CHECK(projected->y == Approx(pixel.y).margin(1e-9));
    }
  }
}

TEST_CASE("the ray basis gives rays that land on their pixels, for both projections", "[camera]") {
  for (const CameraPose& pose : {perspective_pose(), orthographic_pose()}) {
    const Camera camera(pose, 640, 360);
    const pace::world::RayBasis basis = camera.ray_basis();
    for (const glm::dvec2 pixel : {glm::dvec2{0, 0}, glm::dvec2{320, 180}, glm::dvec2{600.25, 17.75}}) {
      const glm::dvec3 origin = basis.origin + pixel.x * basis.origin_dx + pixel.y * basis.origin_dy;
      const glm::dvec3 direction = basis.direction + pixel.x * basis.direction_dx + pixel.y * basis.direction_dy;
      const auto projected = camera.project(origin + 2.9 * direction);
      REQUIRE(projected.has_value());
      CHECK(projected->x == Approx(pixel.x).margin(1e-9));
      CHECK(projected->y == Approx(pixel.y).margin(1e-9));
    }
  }
  // Perspective, 60 degrees: the top-centre direction is 30 degrees above the axis (closed form).
  CameraPose level;
  level.position = {0, 0, 0};
  level.look_at = {0, 0, -1};
  level.fov_y_degrees = 60;
  const pace::world::RayBasis basis = Camera(level, 400, 300).ray_basis();
  const glm::dvec3 top = basis.direction + 200.0 * basis.direction_dx;
  CHECK(std::atan2(top.y, -top.z) == Approx(M_PI / 6).margin(1e-12));
  CHECK(basis.origin_dx == glm::dvec3(0));
}

TEST_CASE("an orthographic camera maps world units to pixels by view_height", "[camera]") {
  CameraPose pose;
  pose.projection = CameraPose::Projection::orthographic;
  pose.position = {0, 0, 10};
  pose.look_at = {0, 0, 0};
  pose.view_height = 4;  // 100 pixels per unit at height 400
  const Camera camera(pose, 600, 400);
  const auto p = camera.project({1, 1, 0});
  REQUIRE(p.has_value());
  CHECK(p->x == Approx(400));  // right of the centre
  CHECK(p->y == Approx(100));  // above the centre: y grows downwards
}

TEST_CASE("points behind the camera do not project", "[camera]") {
  const Camera camera(perspective_pose(), 64, 64);
  CHECK_FALSE(camera.project({1, 2, 10}).has_value());
  CHECK_FALSE(camera.project({1, 2, 6}).has_value());  // the pinhole itself
}

TEST_CASE("a camera rejects impossible poses", "[camera]") {
  CameraPose pose = perspective_pose();
  CHECK_THROWS_AS(Camera(pose, 0, 10), std::invalid_argument);
  pose.look_at = pose.position;
  CHECK_THROWS_WITH(Camera(pose, 10, 10), Catch::Contains("look_at"));
  pose = perspective_pose();
  pose.up = pose.look_at - pose.position;
  CHECK_THROWS_WITH(Camera(pose, 10, 10), Catch::Contains("parallel"));
  pose = perspective_pose();
  pose.fov_y_degrees = 180;
  CHECK_THROWS_WITH(Camera(pose, 10, 10), Catch::Contains("fov_y_degrees"));
  pose = perspective_pose();
  pose.projection = CameraPose::Projection::orthographic;
  pose.view_height = 0;
  CHECK_THROWS_WITH(Camera(pose, 10, 10), Catch::Contains("view_height"));
}
