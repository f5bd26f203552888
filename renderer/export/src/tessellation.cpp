#include "tessellation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/trigonometric.hpp>

#include "pace/scene/scene_evaluator.h"

namespace pace::exporter {
namespace {

constexpr int min_segments = 8;

int round_up_to_4(double n) noexcept { return 4 * static_cast<int>(std::ceil(n / 4.0)); }

// √(‖A‖₁ ‖A‖∞) ≥ the spectral norm of A, the largest stretch of the linear part.
double stretch_bound(const glm::dmat4& m) noexcept {
  double column_sum = 0.0, row_sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    column_sum = std::max(column_sum, std::abs(m[i][0]) + std::abs(m[i][1]) + std::abs(m[i][2]));
    row_sum = std::max(row_sum, std::abs(m[0][i]) + std::abs(m[1][i]) + std::abs(m[2][i]));
  }
  return std::sqrt(column_sum * row_sum);
}

glm::dvec3 unit_sphere_point(double polar, double azimuth) noexcept {
  return {std::sin(polar) * std::cos(azimuth), std::cos(polar), -std::sin(polar) * std::sin(azimuth)};
}

}  // namespace

int circle_segments(double radius_pixels, double tolerance_pixels) noexcept {
  if (!(radius_pixels > tolerance_pixels)) return min_segments;
  if (!std::isfinite(radius_pixels)) return max_tessellation_segments;
  // r (1 − cos(π/n)) ≤ tol  ⇔  n ≥ π / acos(1 − tol / r)
  const double n = std::numbers::pi / std::acos(1.0 - tolerance_pixels / radius_pixels);
  return std::clamp(round_up_to_4(n), min_segments, max_tessellation_segments);
}

double sphere_mesh_depth(int segments) noexcept {
  // Every band's faces are one plane through its four corners (the band between two latitudes
  // and two neighbouring meridians is an isosceles trapezoid; at the poles a triangle). By symmetry
  // one face per band tells the band.
  const int bands = segments / 2;
  const double azimuth = 2.0 * std::numbers::pi / segments;
  double least_distance = 1.0;
  for (int band = 0; band < bands; ++band) {
    const double top = std::numbers::pi * band / bands;
    const double bottom = std::numbers::pi * (band + 1) / bands;
    // Three corners that are not one point (the pole row is).
    const glm::dvec3 a = band == 0 ? unit_sphere_point(bottom, azimuth) : unit_sphere_point(top, 0.0);
    const glm::dvec3 b = unit_sphere_point(bottom, 0.0);
    const glm::dvec3 c = band == 0 ? unit_sphere_point(top, 0.0) : unit_sphere_point(top, azimuth);
    const glm::dvec3 normal = glm::cross(b - a, c - a);
    least_distance = std::min(least_distance, std::abs(glm::dot(normal, a)) / glm::length(normal));
  }
  return 1.0 - least_distance;
}

int sphere_segments(double radius_pixels, double tolerance_pixels) noexcept {
  if (!(radius_pixels > tolerance_pixels)) return min_segments;
  if (!std::isfinite(radius_pixels)) return max_tessellation_segments;
  // A band's face spans about π/n² in both directions, so its circumcircle is √2 wider than a
  // polygon's edge: start from √2 × the circle's count and step up to the first that holds.
  int n = std::max(min_segments, round_up_to_4(std::numbers::sqrt2 * circle_segments(radius_pixels, tolerance_pixels)));
  while (n < max_tessellation_segments && sphere_mesh_depth(n) * radius_pixels > tolerance_pixels) n += 4;
  return std::min(n, max_tessellation_segments);
}

std::vector<double> object_pixel_scales(const scene::Scene& scene, std::span<const double> bounding_radius,
                                        std::span<const double> frames) {
  std::vector<double> scale(scene.objects.size(), 0.0);
  const double height = scene.image.height;
  const double aspect = static_cast<double>(scene.image.width) / height;
  for (const double t : frames) {
    const std::vector<glm::dmat4> world = scene::world_transforms(scene, t);
    const world::CameraPose camera = scene::camera_pose(scene, t);
    const glm::dvec3 forward = glm::normalize(camera.look_at - camera.position);
    const double half_tan = std::tan(0.5 * glm::radians(camera.fov_y_degrees));
    // Off-axis a scene unit across the ray covers sec φ times more than on axis.
    const double widest_secant = std::sqrt(1.0 + half_tan * half_tan * (1.0 + aspect * aspect));
    for (std::size_t i = 0; i < world.size(); ++i) {
      const double stretch = stretch_bound(world[i]);
      double pixels_per_unit = 0.0;
      if (camera.projection == world::CameraPose::Projection::orthographic) {
        pixels_per_unit = height / camera.view_height;
      } else {
        const glm::dvec3 centre(world[i][3]);
        const double nearest = glm::dot(centre - camera.position, forward) - bounding_radius[i] * stretch;
        pixels_per_unit =
            nearest > 0.0 ? 0.5 * height / half_tan * widest_secant / nearest : std::numeric_limits<double>::infinity();
      }
      scale[i] = std::max(scale[i], stretch * pixels_per_unit);
    }
  }
  return scale;
}

}  // namespace pace::exporter
