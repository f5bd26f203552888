// Paths: interpolation, tangents, parameter ranges, B-spline paths, editing and validation.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>
#include <limits>
#include <string>
#include <vector>

#include "error_message.h"
#include "pace/anim/path.h"

using namespace pace::anim;
using pace::test::message_of;

namespace {

double distance(glm::dvec3 a, glm::dvec3 b) { return glm::length(a - b); }

const std::vector<glm::dvec3> square_points{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 1}, {0, 0, 2}};

}  // namespace

TEST_CASE("a Catmull-Rom path passes through its points at u = 0, 1, 2, ...", "[path]") {
  const Path path = Path::catmull_rom(square_points);
  CHECK(path.segment_count() == 4);
  CHECK(path.u_begin() == 0.0);
  CHECK(path.u_end() == 4.0);
  for (std::size_t i = 0; i < square_points.size(); ++i)
    CHECK(distance(path.position(static_cast<double>(i)), square_points[i]) < 1e-14);
  // Interior tangent (P_{i+1} - P_{i-1}) / 2 at point 2.
  const glm::dvec3 tangent = path.derivative(2.0);
  CHECK(distance(tangent, (square_points[3] - square_points[1]) * 0.5) < 1e-14);
}

TEST_CASE("a Catmull-Rom path with given parameters uses them as knot times", "[path]") {
  const std::vector<double> params{0.0, 0.5, 2.0, 2.5, 6.0};
  const Path path = Path::catmull_rom(square_points, params);
  CHECK(path.u_end() == 6.0);
  for (std::size_t i = 0; i < params.size(); ++i) {
    CHECK(path.segment_start(std::min<std::size_t>(i, 3)) == params[std::min<std::size_t>(i, 3)]);
    CHECK(distance(path.position(params[i]), square_points[i]) < 1e-14);
  }
  CHECK(path.segment_at(2.2) == 2);
  CHECK(path.segment_end(2) == 2.5);
}

TEST_CASE("a Hermite path takes the given tangents", "[path]") {
  const std::vector<glm::dvec3> points{{0, 0, 0}, {2, 0, 0}};
  const std::vector<glm::dvec3> tangents{{0, 3, 0}, {0, -3, 0}};
  const Path path = Path::hermite(points, tangents, {0.0, 2.0});
  CHECK(distance(path.derivative(0.0), tangents[0]) < 1e-14);
  CHECK(distance(path.derivative(2.0), tangents[1]) < 1e-14);
  // y(u) on [0, 2] with y(0) = y(2) = 0, y'(0) = 3, y'(2) = -3: y = 3u - 1.5u^2, so y(1) = 1.5.
  CHECK(path.position(1.0).y == Approx(1.5));
  CHECK(path.position(1.0).x == Approx(1.0));
  CHECK(path.second_derivative(1.0).y == Approx(-3.0));
}

TEST_CASE("a B-spline path interpolates its ends and is C2", "[path][bspline]") {
  const Path path = Path::bspline(square_points);
  CHECK(path.is_bspline());
  CHECK(path.segment_count() == 2);
  CHECK(path.u_end() == 2.0);
  CHECK(distance(path.position(0.0), square_points.front()) < 1e-14);
  CHECK(distance(path.position(2.0), square_points.back()) < 1e-14);
  CHECK(distance(path.derivative(0.0), 3.0 * (square_points[1] - square_points[0])) < 1e-13);
  // Interior control points are not on the path.
  double closest = 1e9;
  for (int j = 0; j <= 400; ++j)
    closest = std::min(closest, distance(path.position(2.0 * j / 400.0), square_points[2]));
  CHECK(closest > 0.1);
  // C2 at u = 1: the second derivative just left and right of the knot agree.
  const double h = 1e-7;
  CHECK(distance(path.second_derivative(1.0 - h), path.second_derivative(1.0 + h)) < 1e-5);
}

TEST_CASE("path evaluation clamps u to the domain, end derivatives are one-sided", "[path]") {
  const Path path = Path::catmull_rom(square_points);
  CHECK(path.position(-3.0) == path.position(0.0));
  CHECK(path.position(99.0) == path.position(4.0));
  CHECK(path.derivative(99.0) == path.derivative(4.0));
  CHECK(distance(path.derivative(4.0), square_points[4] - square_points[3]) < 1e-14);
  CHECK(path.position(std::numeric_limits<double>::quiet_NaN()) == path.position(0.0));
  const PathSample sample = path.evaluate(1.3);
  CHECK(sample.position == path.position(1.3));
  CHECK(sample.derivative == path.derivative(1.3));
}

TEST_CASE("moving a path point changes only the segments returned", "[path][editing]") {
  std::vector<glm::dvec3> points;
  for (int i = 0; i < 10; ++i) points.push_back({i, (i % 3) * 0.5, 0.1 * i * i});
  const struct {
    const char* kind;
    Path path;
    std::size_t point, first, last;
  } table[] = {
      {"catmull-rom", Path::catmull_rom(points), 5, 3, 6},
      {"hermite", Path::hermite(points, std::vector<glm::dvec3>(10, glm::dvec3(1, 0, 0))), 5, 4, 5},
      {"bspline", Path::bspline(points), 5, 2, 5},
      {"bspline end", Path::bspline(points), 9, 6, 6},
  };
  for (const auto& row : table) {
    INFO(row.kind);
    Path edited = row.path;
    const SegmentRange range = edited.set_point(row.point, points[row.point] + glm::dvec3(0, 0, 3));
    CHECK(range.first == row.first);
    CHECK(range.last == row.last);
    CHECK(edited.point(row.point) == points[row.point] + glm::dvec3(0, 0, 3));
    for (std::size_t s = 0; s < row.path.segment_count(); ++s) {
      const double u = 0.5 * (row.path.segment_start(s) + row.path.segment_end(s));
      CHECK((edited.position(u) != row.path.position(u)) == range.contains(s));
    }
  }
}

TEST_CASE("bad path input throws std::invalid_argument naming the point", "[path][validation]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(message_of([] { Path::catmull_rom({{0, 0, 0}}); }) == "a Catmull-Rom path needs at least 2 points, got 1");
  CHECK(message_of([&] { Path::catmull_rom({{0, 0, 0}, {1, nan, 0}}); }) == "point 1: coordinate y nan is not finite");
  CHECK(message_of([] {
          Path::catmull_rom({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {0.0, 1.0, 1.0});
        }) == "point 2: parameter 1 is not after point 1's parameter 1");
  CHECK(message_of([] { Path::catmull_rom({{0, 0, 0}, {1, 0, 0}}, {0.0}); }) == "2 points but 1 parameters");
  CHECK(message_of([] {
          Path::bspline({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
        }) == "a B-spline path needs at least 4 points, got 3");
  CHECK(message_of([&] {
          Path::hermite({{0, 0, 0}, {1, 0, 0}}, {{0, 0, 0}, {0, 0, nan}});
        }) == "tangent 1: coordinate z nan is not finite");
  Path path = Path::catmull_rom({{0, 0, 0}, {1, 0, 0}});
  CHECK(message_of([&] { path.set_point(2, {0, 0, 0}); }) == "point 2 does not exist: the path has 2 points");
  CHECK_THROWS_AS(path.set_point(0, {nan, 0, 0}), std::invalid_argument);
}

TEST_CASE("path derivatives agree with central differences of the positions", "[path]") {
  const std::vector<double> params{0.0, 0.4, 1.9, 2.0, 3.5};
  const Path paths[] = {Path::catmull_rom(square_points, params),
                        Path::hermite(square_points, std::vector<glm::dvec3>(5, {0.5, -1.0, 2.0})),
                        Path::bspline(square_points)};
  const double h = 1e-6;  // truncation error h^2 x''' / 6 stays below 1e-8 on the short segment
  for (const Path& path : paths) {
    for (int j = 1; j < 40; ++j) {
      const double u = path.u_begin() + (path.u_end() - path.u_begin()) * (j + 0.37) / 41.0;
      if (path.segment_at(u - h) != path.segment_at(u + h)) continue;  // straddles a knot
      const glm::dvec3 first = (path.position(u + h) - path.position(u - h)) / (2 * h);
      const glm::dvec3 second = (path.derivative(u + h) - path.derivative(u - h)) / (2 * h);
      CHECK(distance(path.derivative(u), first) < 1e-7);
      CHECK(distance(path.second_derivative(u), second) < 1e-6);
    }
  }
}
