// The motion pass's composed projection (trace/src/pixel_projection.h) against
// world::Camera::project, which projects through the camera's orthonormal basis instead of
// inverting its ray basis: the same pixels for points in front, nothing for points behind, for
// perspective and orthographic cameras, alone and after a transform.
#include <random>

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "pace/world/camera.h"
#include "pixel_projection.h"

using namespace pace::world;
using namespace pace::trace;

namespace {

CameraPose oblique_pose(CameraPose::Projection projection) {
  CameraPose pose;
  pose.projection = projection;
  pose.position = {1.5, 4.0, 7.0};
  pose.look_at = {-0.5, 0.3, -1.0};
  pose.up = {0.1, 1.0, 0.0};
  pose.fov_y_degrees = 47;
  pose.view_height = 6;
  pose.near_clip = 0.25;
  return pose;
}

}  // namespace

TEST_CASE("a pixel projection lands where Camera::project does, and nowhere behind the camera", "[aov][motion]") {
  for (const auto kind : {CameraPose::Projection::perspective, CameraPose::Projection::orthographic}) {
    const Camera camera(oblique_pose(kind), 640, 360);
    const PixelProjection projection = PixelProjection::of(camera);
    CHECK(projection.perspective == (kind == CameraPose::Projection::perspective));
    // A transform the projection composes with: a turn, a stretch and a shift.
    const glm::dmat4 transform = glm::scale(
        glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(0.7, -0.2, 1.1)), 0.6, glm::dvec3(0.3, 1.0, -0.2)),
        glm::dvec3(1.3, 0.8, 1.1));
    const PixelProjection composed = projection.after(transform);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(-12.0, 12.0);
    int in_front = 0, behind = 0;
    for (int n = 0; n < 2000; ++n) {
      const glm::dvec3 p{coordinate(random), coordinate(random), coordinate(random)};
      for (const bool transformed : {false, true}) {
        const glm::dvec3 world = transformed ? glm::dvec3(transform * glm::dvec4(p, 1.0)) : p;
        const std::optional<glm::dvec2> expected = camera.project(world);
        glm::dvec2 pixel{-1.0};
        const bool landed = (transformed ? composed : projection).project(glm::dvec4(p, 1.0), pixel);
        REQUIRE(landed == expected.has_value());
        if (!landed) {
          ++behind;
          continue;
        }
        ++in_front;
        // Relative to the pixel's distance from the image (points near the pinhole plane land far).
        const double scale = 1.0 + glm::length(*expected);
        CHECK(std::abs(pixel.x - expected->x) <= 1e-9 * scale);
        CHECK(std::abs(pixel.y - expected->y) <= 1e-9 * scale);
      }
    }
    CHECK(in_front > 1000);
    CHECK(behind > 500);
    // The look-at point is the image's centre (its pixel by hand: half the size).
    glm::dvec2 centre;
    REQUIRE(projection.project(glm::dvec4(-0.5, 0.3, -1.0, 1.0), centre));
    CHECK(centre.x == Approx(320.0).margin(1e-9));
    CHECK(centre.y == Approx(180.0).margin(1e-9));
  }
}
