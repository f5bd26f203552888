// The passes beside the beauty (depth, normal, motion) against closed forms: each pixel's ray is
// derived here from the camera's field of view, intersected with the shape by hand, and the pass
// compared with that hit's distance along the view axis, its normal and where the same surface
// point projects next frame. One sample per pixel (the pixel centre), so every pixel is one ray.
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

#include <catch2/catch.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "pace/image/aov.h"
#include "pace/image/cryptomatte.h"
#include "pace/trace/renderer.h"
#include "pace/world/shapes.h"
#include "render_test_support.h"

using namespace pace::image;
using namespace pace::world;
using namespace pace::trace;
using namespace pace::test;

namespace {

constexpr int aov_width = 64;
constexpr int aov_height = 48;
constexpr double fov_degrees = 40;
const AovSelection all_passes{true, true, true, false};

// A camera at `eye` looking down -z (right +x, up +y): pixel (i, j)'s centre ray, with unit length
// along the view axis, by the pinhole model: x = (2 (i + ½) / w − 1) tan(fov/2) w/h, y likewise.
glm::dvec3 centre_direction(int i, int j) {
  const double half_height = std::tan(glm::radians(fov_degrees) / 2);
  const double half_width = half_height * aov_width / aov_height;
  const double sx = 2.0 * (i + 0.5) / aov_width - 1.0;
  const double sy = 1.0 - 2.0 * (j + 0.5) / aov_height;
  return {sx * half_width, sy * half_height, -1.0};
}

// Where a world point lands in pixels for that camera (the inverse of centre_direction).
glm::dvec2 project_by_hand(glm::dvec3 eye, glm::dvec3 point) {
  const glm::dvec3 d = point - eye;
  const double half_height = std::tan(glm::radians(fov_degrees) / 2);
  const double half_width = half_height * aov_width / aov_height;
  const double sx = (d.x / -d.z) / half_width;
  const double sy = (d.y / -d.z) / half_height;
  return {(sx + 1.0) * aov_width / 2, (1.0 - sy) * aov_height / 2};
}

CameraPose looking_down_z(glm::dvec3 eye) {
  CameraPose pose;
  pose.position = eye;
  pose.look_at = eye + glm::dvec3(0, 0, -1);
  pose.up = {0, 1, 0};
  pose.fov_y_degrees = fov_degrees;
  return pose;
}

// The ray parameter of the first hit of eye + t d on the sphere, when the ray passes the centre at
// least 5 % of the radius inside the outline (discriminant / 4a = r² − distance²); nothing near the
// outline, where a pixel may be partly covered. `clear_miss` likewise, 5 % outside.
std::optional<double> sphere_hit(glm::dvec3 eye, glm::dvec3 d, glm::dvec3 centre, double radius, bool& clear_miss) {
  const glm::dvec3 o = eye - centre;
  const double a = glm::dot(d, d), b = 2 * glm::dot(o, d), c = glm::dot(o, o) - radius * radius;
  const double discriminant = b * b - 4 * a * c;
  const double margin = 0.1 * 4 * a * radius * radius;
  clear_miss = discriminant < -margin;
  if (discriminant < margin) return std::nullopt;
  return (-b - std::sqrt(discriminant)) / (2 * a);
}

float pass(const Image& image, int x, int y, int channel) {
  return image.aovs[(static_cast<std::size_t>(y) * image.width + x) * image.aov_names.size() + channel];
}

FrameDescription one_instance(const CameraPose& camera, glm::dvec3 position) {
  FrameDescription frame;
  frame.camera = camera;
  frame.lights = {ambient_light()};
  frame.instances = {instance_at(0, position)};
  return frame;
}

}  // namespace

TEST_CASE("the passes are named Z, N.X/Y/Z, motion.X/Y in that order, only those asked for", "[render][aov]") {
  CHECK(aov_channel_names(all_passes) == std::vector<std::string>{"Z", "N.X", "N.Y", "N.Z", "motion.X", "motion.Y"});
  CHECK(aov_channel_names(parse_aov_list("motion,depth")) == std::vector<std::string>{"Z", "motion.X", "motion.Y"});
  CHECK(format_aov_list(parse_aov_list("normal,depth")) == "depth,normal");
  CHECK_THROWS_WITH(parse_aov_list("depth,colour"), Catch::Contains("unknown pass \"colour\""));
  CHECK_THROWS_WITH(parse_aov_list("depth,depth"), Catch::Contains("named twice"));
  CHECK_THROWS_WITH(parse_aov_list(""), Catch::Contains("unknown pass \"\""));
}

TEST_CASE("depth and normal of a perspective sphere match the ray-sphere intersection", "[render][aov]") {
  const glm::dvec3 eye{0.3, -0.2, 6}, centre{0.4, 0.1, 0};
  const double radius = 1.3;
  const RenderSettings settings{aov_width, aov_height, 1, 0, 0};
  Renderer renderer({make_sphere(radius)}, settings, all_passes);
  const Image image = renderer.render(one_instance(looking_down_z(eye), centre));
  REQUIRE(image.aov_names.size() == 6);
  int inside = 0, outside = 0;
  for (int j = 0; j < aov_height; ++j) {
    for (int i = 0; i < aov_width; ++i) {
      const glm::dvec3 d = centre_direction(i, j);
      bool clear_miss = false;
      const std::optional<double> t = sphere_hit(eye, d, centre, radius, clear_miss);
      if (t) {
        ++inside;
        const glm::dvec3 normal = (eye + *t * d - centre) / radius;
        CHECK(image.alpha(i, j) == 1.0f);
        CHECK(pass(image, i, j, 0) == Approx(*t).epsilon(1e-5));  // d has unit length along the view axis
        CHECK(pass(image, i, j, 1) == Approx(normal.x).margin(1e-4));
        CHECK(pass(image, i, j, 2) == Approx(normal.y).margin(1e-4));
        CHECK(pass(image, i, j, 3) == Approx(normal.z).margin(1e-4));
      } else if (clear_miss) {
        ++outside;
        CHECK(pass(image, i, j, 0) == std::numeric_limits<float>::infinity());
        for (int c = 1; c < 6; ++c) CHECK(pass(image, i, j, c) == 0.0f);
      }
    }
  }
  CHECK(inside > 200);
  CHECK(outside > 200);
}

TEST_CASE("depth and normal of a box and a plane seen at an angle match their planes' intersections", "[render][aov]") {
  // A box of half size 0.5 at the origin under a tilted plane y = -0.5 ... from above, orthographic:
  // every ray is straight down, so depth is 10 − 0.5 on the box's top and 10 + 0.5 on the floor.
  const RenderSettings settings{aov_width, aov_height, 1, 0, 0};
  Renderer renderer({make_box({1, 1, 1}), make_plane({40, 40})}, settings, {true, true, false, false});
  FrameDescription frame;
  frame.camera = top_view(4);  // 12 pixels per world unit
  frame.lights = {ambient_light()};
  frame.instances = {instance_at(0, {0, 0, 0}), instance_at(1, {0, -0.5, 0})};
  const Image top = renderer.render(frame);
  const double pixels_per_unit = aov_height / 4.0;
  for (int j = 0; j < aov_height; ++j) {
    for (int i = 0; i < aov_width; ++i) {
      const double x = (i + 0.5 - aov_width / 2.0) / pixels_per_unit,
                   z = (j + 0.5 - aov_height / 2.0) / pixels_per_unit;
      const bool on_box = std::abs(x) < 0.5 && std::abs(z) < 0.5;
      CHECK(pass(top, i, j, 0) == Approx(on_box ? 9.5 : 10.5).epsilon(1e-6));
      CHECK(pass(top, i, j, 1) == Approx(0).margin(1e-6));
      CHECK(pass(top, i, j, 2) == Approx(1).epsilon(1e-6));
      CHECK(pass(top, i, j, 3) == Approx(0).margin(1e-6));
    }
  }
  // The floor alone through a perspective camera looking down -z from (0, 2, 6): the ray eye + t d
  // meets y = -0.5 at t = (−0.5 − eye.y) / d.y; the normal is +y (it faces the camera).
  frame.camera = looking_down_z({0, 2, 6});
  frame.instances = {instance_at(1, {0, -0.5, 0})};
  const Image floor = renderer.render(frame);
  int checked = 0;
  for (int j = aov_height / 2 + 1; j < aov_height; ++j) {
    for (int i = 0; i < aov_width; ++i) {
      const glm::dvec3 d = centre_direction(i, j);
      const double t = (-0.5 - 2.0) / d.y;
      if (std::abs(t * d.x) > 19 || t * -d.z > 25) continue;  // beyond the 40 x 40 patch (from z = 6 to -14+)
      ++checked;
      CHECK(pass(floor, i, j, 0) == Approx(t).epsilon(1e-5));
      CHECK(pass(floor, i, j, 2) == Approx(1).epsilon(1e-6));
    }
  }
  CHECK(checked > 500);
}

TEST_CASE("the motion of a translating sphere is where each surface point projects next frame", "[render][aov]") {
  const glm::dvec3 eye{0, 0, 6}, centre{-0.5, 0.2, 0}, step{0.3, -0.15, 0.4};
  const double radius = 1.1;
  const RenderSettings settings{aov_width, aov_height, 1, 0, 0};
  Renderer renderer({make_sphere(radius)}, settings, {false, false, true, false});
  const FrameDescription frame = one_instance(looking_down_z(eye), centre);
  const FrameDescription following = one_instance(looking_down_z(eye), centre + step);
  const FramePasses next{&following, {0}, {}};
  const Image image = renderer.render(frame, nullptr, &next);
  int inside = 0;
  for (int j = 0; j < aov_height; ++j) {
    for (int i = 0; i < aov_width; ++i) {
      const glm::dvec3 d = centre_direction(i, j);
      bool clear_miss = false;
      const std::optional<double> t = sphere_hit(eye, d, centre, radius, clear_miss);
      if (!t) continue;
      ++inside;
      const glm::dvec3 point = eye + *t * d;
      const glm::dvec2 expected = project_by_hand(eye, point + step) - glm::dvec2(i + 0.5, j + 0.5);
      CHECK(pass(image, i, j, 0) == Approx(expected.x).margin(2e-3));
      CHECK(pass(image, i, j, 1) == Approx(expected.y).margin(2e-3));
    }
  }
  CHECK(inside > 200);
  // Without a next frame (the range's last), or with the object gone from it, motion is 0.
  const FramePasses gone{&following, {-1}, {}};
  for (const Image& still : {renderer.render(frame), renderer.render(frame, nullptr, &gone)}) {
    bool all_zero = true;
    for (const float value : still.aovs) all_zero = all_zero && value == 0.0f;
    CHECK(all_zero);
  }
}

TEST_CASE("with the camera moving too, the motion is where each point projects from next frame's eye",
          "[render][aov]") {
  // The sphere still (its transform kept: each world point stays put), and stepping while it
  // turns 0.5 rad about +y (its surface point p goes to centre + step + R (p − centre)), both
  // seen from an eye that steps; the hand projection uses next frame's eye.
  const glm::dvec3 eye{0, 0, 6}, eye_step{-0.4, 0.25, 0.5}, centre{0.3, -0.2, 0};
  const double radius = 1.1, turn = 0.5;
  Renderer renderer({make_sphere(radius)}, {aov_width, aov_height, 1, 0, 0}, {false, false, true, false});
  for (const bool moves : {false, true}) {
    const glm::dvec3 step = moves ? glm::dvec3(0.2, 0.1, -0.3) : glm::dvec3(0.0);
    const FrameDescription frame = one_instance(looking_down_z(eye), centre);
    FrameDescription following = one_instance(looking_down_z(eye + eye_step), centre + step);
    if (moves) following.instances[0].transform_open *= glm::rotate(glm::dmat4(1.0), turn, glm::dvec3(0, 1, 0));
    const FramePasses next{&following, {0}, {}};
    const Image image = renderer.render(frame, nullptr, &next);
    int inside = 0;
    for (int j = 0; j < aov_height; ++j) {
      for (int i = 0; i < aov_width; ++i) {
        bool clear_miss = false;
        const glm::dvec3 d = centre_direction(i, j);
        const std::optional<double> t = sphere_hit(eye, d, centre, radius, clear_miss);
        if (!t) continue;
        ++inside;
        const glm::dvec3 from_centre = eye + *t * d - centre;
        const double c = std::cos(moves ? turn : 0.0), s = std::sin(moves ? turn : 0.0);
        const glm::dvec3 turned{c * from_centre.x + s * from_centre.z, from_centre.y,
                                -s * from_centre.x + c * from_centre.z};
        const glm::dvec2 expected =
            project_by_hand(eye + eye_step, centre + step + turned) - glm::dvec2(i + 0.5, j + 0.5);
        CHECK(pass(image, i, j, 0) == Approx(expected.x).margin(2e-3));
        CHECK(pass(image, i, j, 1) == Approx(expected.y).margin(2e-3));
      }
    }
    CHECK(inside > 200);
  }
}

TEST_CASE("the motion of a deforming mesh follows each point to next frame's vertices", "[render][aov][deform]") {
  // A unit square in y = 0 seen from above (12 pixels per unit) grows to twice its size about its
  // centre (0.25, 0, -0.25): the point at p goes to c + 2 (p − c), a step of (p − c) · 12 pixels.
  Prototype square;
  const glm::vec3 c{0.25f, 0, -0.25f};
  square.mesh.positions = {c + glm::vec3(-0.5f, 0, -0.5f), c + glm::vec3(0.5f, 0, -0.5f), c + glm::vec3(0.5f, 0, 0.5f),
                           c + glm::vec3(-0.5f, 0, 0.5f)};
  square.mesh.indices = {0, 1, 2, 0, 2, 3};
  square.deforming = true;
  const RenderSettings settings{aov_width, aov_height, 1, 0, 0};
  Renderer renderer({square}, settings, {false, false, true, false});
  FrameDescription frame;
  frame.camera = top_view(4);
  frame.lights = {ambient_light()};
  frame.instances = {instance_at(0, {0, 0, 0})};
  FrameDescription following = frame;
  std::vector<glm::vec3> grown;
  for (const glm::vec3& p : square.mesh.positions) grown.push_back(c + 2.0f * (p - c));
  following.deformed = {{0, grown, {}}};
  const FramePasses next{&following, {0}, {}};
  const Image image = renderer.render(frame, nullptr, &next);
  const double pixels_per_unit = aov_height / 4.0;
  int covered = 0;
  for (int j = 0; j < aov_height; ++j) {
    for (int i = 0; i < aov_width; ++i) {
      if (image.alpha(i, j) != 1.0f) continue;
      ++covered;
      const double x = (i + 0.5 - aov_width / 2.0) / pixels_per_unit,
                   z = (j + 0.5 - aov_height / 2.0) / pixels_per_unit;
      CHECK(pass(image, i, j, 0) == Approx((x - c.x) * pixels_per_unit).margin(1e-3));
      CHECK(pass(image, i, j, 1) == Approx((z - c.z) * pixels_per_unit).margin(1e-3));
    }
  }
  CHECK(covered == 144);
}

TEST_CASE("the passes are byte-identical on 1 and 4 threads, with motion blur and 4 samples", "[render][aov]") {
  const glm::dvec3 eye{0, 0, 6};
  FrameDescription frame = one_instance(looking_down_z(eye), {0, 0, 0});
  frame.instances[0].transform_close = translation({0.4, 0.1, 0});
  const FrameDescription following = one_instance(looking_down_z(eye), {0.5, 0.2, 0.1});
  const FramePasses next{&following, {0}, {}};
  std::vector<Image> images;
  for (const int threads : {1, 4}) {
    Renderer renderer({make_sphere(1)}, {aov_width, aov_height, 4, threads, 0.5}, all_passes);
    images.push_back(renderer.render(frame, nullptr, &next));
  }
  REQUIRE(images[0].aovs.size() == images[1].aovs.size());
  CHECK(std::memcmp(images[0].aovs.data(), images[1].aovs.data(), images[0].aovs.size() * sizeof(float)) == 0);
}

TEST_CASE("Cryptomatte coverages sum to alpha, ranked highest first, with the instances' IDs", "[render][aov]") {
  // Two spheres overlapping on screen, one motion-blurred, 16 samples: edge pixels mix both
  // objects and the background.
  const float near_id = cryptomatte_id("near"), far_id = cryptomatte_id("far");
  FrameDescription frame = one_instance(looking_down_z({0, 0, 6}), {-0.4, 0, 1});
  frame.instances.push_back(instance_at(0, {0.5, 0.2, 0}));
  frame.instances[0].transform_close = translation({-0.1, 0, 1});
  FramePasses passes;
  passes.object_ids = {near_id, far_id};
  Renderer renderer({make_sphere(0.8)}, {aov_width, aov_height, 16, 0, 0.5}, AovSelection{false, false, false, true});
  const Image image = renderer.render(frame, nullptr, &passes);
  REQUIRE(image.aov_names.size() == 12);
  int mixed = 0, both = 0;
  for (int j = 0; j < aov_height; ++j) {
    for (int i = 0; i < aov_width; ++i) {
      float sum = 0, previous = 2;
      for (int rank = 0; rank < 6; ++rank) {
        const float id = pass(image, i, j, 2 * rank), coverage = pass(image, i, j, 2 * rank + 1);
        CHECK(coverage <= previous);
        previous = coverage;
        if (coverage > 0) CHECK((id == near_id || id == far_id));
        if (coverage == 0) CHECK(id == 0.0f);
        sum += coverage;
      }
      CHECK(sum == Approx(image.alpha(i, j)).margin(1e-6));
      mixed += image.alpha(i, j) > 0 && image.alpha(i, j) < 1;
      both += pass(image, i, j, 3) > 0;
    }
  }
  CHECK(mixed > 20);
  CHECK(both > 20);  // pixels where both objects have coverage
}
