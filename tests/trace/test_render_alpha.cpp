// Alpha is coverage: the fraction of a pixel's samples that hit geometry. Checked against the
// exact area of a disc inside each pixel square and the exact fraction of the shutter a moving
// sphere covers a point, both integrated here independently of the renderer.
#include <algorithm>
#include <cmath>
#include <functional>

#include <catch2/catch.hpp>

#include "pace/trace/renderer.h"
#include "pace/world/render_limits.h"
#include "pace/world/shapes.h"
#include "render_test_support.h"

using namespace pace::image;
using namespace pace::world;
using namespace pace::trace;
using namespace pace::test;

namespace {

// Midpoint rule over [a, b] with `steps` pieces: the reference integrals below.
double integrate(const std::function<double(double)>& f, double a, double b, int steps) {
  const double h = (b - a) / steps;
  double sum = 0;
  for (int i = 0; i < steps; ++i) sum += f(a + (i + 0.5) * h);
  return sum * h;
}

// Area of [x0, x1] x [y0, y1] inside the disc of radius r about the origin: the integral over x of
// the part of [y0, y1] within the chord |y| <= sqrt(r^2 - x^2).
double disc_area_in_square(double r, double x0, double x1, double y0, double y1) {
  return integrate(
      [&](double x) {
        const double half_chord = std::sqrt(std::max(0.0, r * r - x * x));
        return std::max(0.0, std::min(y1, half_chord) - std::max(y0, -half_chord));
      },
      x0, x1, 20000);
}

// World rectangle of pixel (i, j) under top_view(view_height) for a width x height image: image x
// is world x, image y is world z (the disc is symmetric, so the sign of z does not matter).
struct PixelSquare {
  double x0, x1, z0, z1;
};
PixelSquare pixel_square(int i, int j, int width, int height, double view_height) {
  const double size = view_height / height;
  const double left = -0.5 * size * width;
  const double top = -0.5 * view_height;
  return {left + i * size, left + (i + 1) * size, top + j * size, top + (j + 1) * size};
}

}  // namespace

TEST_CASE("alpha of a disc seen orthographically is the disc's area in each pixel", "[render][alpha]") {
  // A sphere of radius 1.3 through a 4-unit-high view on 14 x 14 pixels: its silhouette crosses
  // pixels at every fraction. 1024 stratified samples put a straight edge within ~1% of its area.
  constexpr int side = 14;
  constexpr double view_height = 4.0;
  constexpr double radius = 1.3;
  const glm::vec3 background{0.05f, 0.06f, 0.09f};
  FrameDescription frame;
  frame.camera = top_view(view_height);
  frame.lights = {ambient_light()};
  frame.instances = {instance_at(0, {0, 0, 0}, {0.5, 0.25, 1.0})};
  frame.background = glm::dvec3(background);
  const Image image = Renderer({make_sphere(radius)}, {side, side, max_samples, 0, 0.0}).render(frame);

  int inside = 0, outside = 0, edge = 0;
  for (int j = 0; j < side; ++j) {
    for (int i = 0; i < side; ++i) {
      INFO("pixel " << i << ", " << j);
      const PixelSquare square = pixel_square(i, j, side, side, view_height);
      const double pixel_area = (square.x1 - square.x0) * (square.z1 - square.z0);
      const double covered = disc_area_in_square(radius, square.x0, square.x1, square.z0, square.z1) / pixel_area;
      const float alpha = image.alpha(i, j);
      if (covered > 1 - 1e-12) {
        CHECK(alpha == 1.0f);
        ++inside;
      } else if (covered < 1e-12) {
        CHECK(alpha == 0.0f);
        ++outside;
      } else {
        CHECK(alpha == Approx(covered).margin(0.015));
        ++edge;
      }
      // Colour and alpha tell the same story: RGB = A * albedo + (1 - A) * background.
      const glm::vec3 expected = alpha * glm::vec3(0.5f, 0.25f, 1.0f) + (1.0f - alpha) * background;
      CHECK(image.pixel(i, j).b == Approx(expected.b).margin(1e-4));
    }
  }
  CHECK(inside > 0);
  CHECK(outside > 0);
  CHECK(edge > 20);
}

TEST_CASE("at one sample alpha is 1 where the pixel centre hits and 0 where it misses", "[render][alpha]") {
  FrameDescription frame;
  frame.camera = top_view(4.0);
  frame.lights = {ambient_light()};
  frame.instances = {instance_at(0, {0, 0, 0})};
  const Image image = Renderer({make_sphere(1.0)}, {40, 40, 1, 0, 0.0}).render(frame);
  for (int j = 0; j < 40; ++j) {
    for (int i = 0; i < 40; ++i) {
      // Pixel centre in world units: 0.1 per pixel, the image centre at the origin.
      const double x = (i + 0.5) * 0.1 - 2.0, z = (j + 0.5) * 0.1 - 2.0;
      const double distance = std::hypot(x, z);
      if (std::abs(distance - 1.0) < 1e-3) continue;  // too close to the silhouette to call
      INFO("pixel " << i << ", " << j);
      CHECK(image.alpha(i, j) == (distance < 1.0 ? 1.0f : 0.0f));
    }
  }
}

TEST_CASE("alpha of a motion-blurred streak is the fraction of the shutter the sphere covers",
          "[render][alpha][motion_blur]") {
  // A sphere of radius 0.5 moving from x = -1 to x = +1 over the shutter, seen from above on
  // 100 x 50 pixels of 0.04 units. A point (x, z) is covered while |x - (2t - 1)| < sqrt(r^2 - z^2):
  // a t-interval of length sqrt(r^2 - z^2) clipped to [0, 1]; averaged here over the pixel square.
  constexpr int width = 100, height = 50;
  constexpr double view_height = 2.0, radius = 0.5;
  FrameDescription frame;
  frame.camera = top_view(view_height);
  frame.lights = {ambient_light()};
  Instance ball = instance_at(0, {-1, 0, 0});
  ball.transform_close = translation({1, 0, 0});
  frame.instances = {ball};
  const Image image = Renderer({make_sphere(radius)}, {width, height, max_samples, 0, 1.0}).render(frame);

  const auto shutter_fraction = [&](double x, double z) {
    const double half_chord = std::sqrt(std::max(0.0, radius * radius - z * z));
    // Centre 2t - 1 within half_chord of x: t in [(x - half_chord + 1) / 2, (x + half_chord + 1) / 2].
    const double t0 = std::clamp((x - half_chord + 1) / 2, 0.0, 1.0);
    const double t1 = std::clamp((x + half_chord + 1) / 2, 0.0, 1.0);
    return t1 - t0;
  };
  // Along the path's middle row, where the chord hardly varies across the pixel (half the shutter
  // at the centre, less towards either end), and near the streak's edges, where it varies across
  // the pixel as fast as with time: there a time correlated with the position in the pixel would
  // bias the estimate.
  const int pixels[][2] = {{50, 25}, {30, 25}, {20, 25}, {80, 25}, {70, 24}, {40, 26},
                           {60, 25}, {50, 13}, {50, 36}, {35, 14}, {64, 35}};
  for (const auto& pixel : pixels) {
    const int i = pixel[0], j = pixel[1];
    INFO("pixel " << i << ", " << j);
    const PixelSquare square = pixel_square(i, j, width, height, view_height);
    const auto along_z = [&](double x) {
      return integrate([&](double z) { return shutter_fraction(x, z); }, square.z0, square.z1, 64);
    };
    const double area = (square.x1 - square.x0) * (square.z1 - square.z0);
    const double expected = integrate(along_z, square.x0, square.x1, 64) / area;
    CHECK(expected > 0.05);
    CHECK(image.alpha(i, j) == Approx(expected).margin(0.02));
  }
  // Centre of the path: covered for exactly half the shutter.
  CHECK(shutter_fraction(0, 0) == 0.5);
}
