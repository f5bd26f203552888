#include "pace/world/shapes.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/core.h>
#include <glm/gtc/constants.hpp>

namespace pace::world {
namespace {

void require_positive(double value, const char* shape, const char* parameter) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(fmt::format("{}: {} {} must be positive and finite", shape, parameter, value));
  }
}

Prototype mesh_prototype(std::string name) {
  Prototype prototype;
  prototype.kind = Prototype::Kind::mesh;
  prototype.name = std::move(name);
  return prototype;
}

// Appends a flat quad a-b-c-d (counter-clockwise seen from the side `normal` points to).
void add_quad(TriangleMesh& mesh, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 normal) {
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  for (const glm::vec3& corner : {a, b, c, d}) {
    mesh.positions.push_back(corner);
    mesh.normals.push_back(normal);
  }
  for (const std::uint32_t corner : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + corner);
}

}  // namespace

Prototype make_sphere(double radius) {
  require_positive(radius, "sphere", "radius");
  Prototype prototype;
  prototype.kind = Prototype::Kind::sphere;
  prototype.sphere_radius = radius;
  prototype.name = "sphere";
  return prototype;
}

Prototype make_sphere_mesh(double radius, int segments) {
  require_positive(radius, "sphere", "radius");
  if (segments < 8 || segments % 4 != 0)
    throw std::invalid_argument(
        fmt::format("sphere mesh: {} segments, expected a multiple of 4 of at least 8", segments));
  Prototype prototype = mesh_prototype("sphere mesh");
  TriangleMesh& m = prototype.mesh;
  const int bands = segments / 2;
  // Rows of segments + 1 vertices (the seam twice) from the north pole (y = r) to the south pole.
  for (int band = 0; band <= bands; ++band) {
    const double polar = glm::pi<double>() * band / bands;
    for (int meridian = 0; meridian <= segments; ++meridian) {
      const double azimuth = 2.0 * glm::pi<double>() * meridian / segments;
      const glm::dvec3 direction{std::sin(polar) * std::cos(azimuth), std::cos(polar),
                                 -std::sin(polar) * std::sin(azimuth)};
      m.positions.push_back(glm::vec3(radius * direction));
      m.normals.push_back(glm::normalize(glm::vec3(direction)));
    }
  }
  const auto at = [segments](int band, int meridian) {
    return static_cast<std::uint32_t>(band * (segments + 1) + meridian);
  };
  for (int band = 0; band < bands; ++band) {
    for (int meridian = 0; meridian < segments; ++meridian) {
      const std::uint32_t a = at(band, meridian), b = at(band + 1, meridian);
      const std::uint32_t c = at(band + 1, meridian + 1), d = at(band, meridian + 1);
      // The pole rows collapse to a point: one triangle there, two elsewhere.
      if (band > 0) m.indices.insert(m.indices.end(), {a, b, d});
      if (band + 1 < bands) m.indices.insert(m.indices.end(), {d, b, c});
    }
  }
  return prototype;
}

Prototype make_box(glm::dvec3 size) {
  require_positive(size.x, "box", "size.x");
  require_positive(size.y, "box", "size.y");
  require_positive(size.z, "box", "size.z");
  Prototype prototype = mesh_prototype("box");
  const glm::vec3 h = glm::vec3(size * 0.5);
  TriangleMesh& m = prototype.mesh;
  // Each face separately so that its corners carry the face normal (flat shading).
  add_quad(m, {h.x, -h.y, h.z}, {h.x, -h.y, -h.z}, {h.x, h.y, -h.z}, {h.x, h.y, h.z}, {1, 0, 0});
  add_quad(m, {-h.x, -h.y, -h.z}, {-h.x, -h.y, h.z}, {-h.x, h.y, h.z}, {-h.x, h.y, -h.z}, {-1, 0, 0});
  add_quad(m, {-h.x, h.y, h.z}, {h.x, h.y, h.z}, {h.x, h.y, -h.z}, {-h.x, h.y, -h.z}, {0, 1, 0});
  add_quad(m, {-h.x, -h.y, -h.z}, {h.x, -h.y, -h.z}, {h.x, -h.y, h.z}, {-h.x, -h.y, h.z}, {0, -1, 0});
  add_quad(m, {-h.x, -h.y, h.z}, {h.x, -h.y, h.z}, {h.x, h.y, h.z}, {-h.x, h.y, h.z}, {0, 0, 1});
  add_quad(m, {h.x, -h.y, -h.z}, {-h.x, -h.y, -h.z}, {-h.x, h.y, -h.z}, {h.x, h.y, -h.z}, {0, 0, -1});
  return prototype;
}

Prototype make_plane(glm::dvec2 size) {
  require_positive(size.x, "plane", "size.x");
  require_positive(size.y, "plane", "size.y");
  Prototype prototype = mesh_prototype("plane");
  const float hx = static_cast<float>(0.5 * size.x);
  const float hz = static_cast<float>(0.5 * size.y);
  add_quad(prototype.mesh, {-hx, 0, hz}, {hx, 0, hz}, {hx, 0, -hz}, {-hx, 0, -hz}, {0, 1, 0});
  return prototype;
}

Prototype make_cylinder(double radius, double height, int segments) {
  require_positive(radius, "cylinder", "radius");
  require_positive(height, "cylinder", "height");
  if (segments < 3) throw std::invalid_argument(fmt::format("cylinder: {} segments, expected at least 3", segments));
  Prototype prototype = mesh_prototype("cylinder");
  TriangleMesh& m = prototype.mesh;
  const float r = static_cast<float>(radius);
  const float top = static_cast<float>(0.5 * height);
  const auto ring = [segments](int segment) {
    const double angle = 2.0 * glm::pi<double>() * segment / segments;
    return glm::vec3(static_cast<float>(std::cos(angle)), 0.0f, static_cast<float>(-std::sin(angle)));
  };
  // Side: a bottom and a top vertex per segment, normals radial (smooth shading).
  for (int segment = 0; segment < segments; ++segment) {
    const glm::vec3 direction = ring(segment);
    m.positions.push_back({r * direction.x, -top, r * direction.z});
    m.positions.push_back({r * direction.x, top, r * direction.z});
    m.normals.push_back(direction);
    m.normals.push_back(direction);
  }
  for (int segment = 0; segment < segments; ++segment) {
    const auto bottom0 = static_cast<std::uint32_t>(2 * segment);
    const auto bottom1 = static_cast<std::uint32_t>(2 * ((segment + 1) % segments));
    for (const std::uint32_t index : {bottom0, bottom1, bottom1 + 1, bottom0, bottom1 + 1, bottom0 + 1}) {
      m.indices.push_back(index);
    }
  }
  // Caps: a centre vertex and their own rim vertices, so the rim normals are the cap's.
  for (const float y : {top, -top}) {
    const glm::vec3 normal{0.0f, y > 0 ? 1.0f : -1.0f, 0.0f};
    const auto centre = static_cast<std::uint32_t>(m.positions.size());
    m.positions.push_back({0.0f, y, 0.0f});
    m.normals.push_back(normal);
    for (int segment = 0; segment < segments; ++segment) {
      const glm::vec3 direction = ring(segment);
      m.positions.push_back({r * direction.x, y, r * direction.z});
      m.normals.push_back(normal);
    }
    for (int segment = 0; segment < segments; ++segment) {
      const std::uint32_t a = centre + 1 + static_cast<std::uint32_t>(segment);
      const std::uint32_t b = centre + 1 + static_cast<std::uint32_t>((segment + 1) % segments);
      // Counter-clockwise seen from outside the cap.
      if (y > 0) {
        m.indices.insert(m.indices.end(), {centre, a, b});
      } else {
        m.indices.insert(m.indices.end(), {centre, b, a});
      }
    }
  }
  return prototype;
}

}  // namespace pace::world
