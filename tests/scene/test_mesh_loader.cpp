#include <algorithm>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "pace/scene/mesh_loader.h"
#include "scratch_directory.h"

using namespace pace::world;
using namespace pace::scene;
using namespace pace::test;

TEST_CASE("an OBJ quad becomes two triangles over its four corners", "[mesh_loader]") {
  const ScratchDirectory directory;
  const std::string path = directory.file("quad.obj");
  write_text(path,
             "# a unit square in z = 0\n"
             "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
             "f 1 2 3 4\n");
  const Prototype prototype = load_obj_mesh(path);
  CHECK(prototype.kind == Prototype::Kind::mesh);
  CHECK(prototype.name == "quad.obj");
  CHECK(prototype.mesh.positions.size() == 4);
  REQUIRE(prototype.mesh.indices.size() == 6);
  CHECK(prototype.mesh.normals.empty());  // none in the file: geometric normals
  // Whichever diagonal the triangulation picks, the two triangles tile the unit square.
  double area = 0;
  for (std::size_t t = 0; t < 2; ++t) {
    const glm::vec3 a = prototype.mesh.positions[prototype.mesh.indices[3 * t]];
    const glm::vec3 b = prototype.mesh.positions[prototype.mesh.indices[3 * t + 1]];
    const glm::vec3 c = prototype.mesh.positions[prototype.mesh.indices[3 * t + 2]];
    const double triangle_area = 0.5 * glm::length(glm::cross(b - a, c - a));
    CHECK(triangle_area == Approx(0.5));
    area += triangle_area;
  }
  CHECK(area == Approx(1.0));
  const glm::vec3 square[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (const glm::vec3& corner : square) {
    CHECK(std::find(prototype.mesh.positions.begin(), prototype.mesh.positions.end(), corner) !=
          prototype.mesh.positions.end());
  }
}

TEST_CASE("OBJ normals are kept per vertex and normalised", "[mesh_loader]") {
  const ScratchDirectory directory;
  const std::string path = directory.file("tri.obj");
  write_text(path,
             "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
             "vn 0 0 2\nvn 1 0 0\n"
             "f 1//1 2//1 3//1\n"
             "f 1//2 3//2 4//2\n");  // vertices 1 and 3 appear with two different normals
  const Prototype prototype = load_obj_mesh(path);
  CHECK(prototype.mesh.indices.size() == 6);
  CHECK(prototype.mesh.positions.size() == 6);  // (position, normal) pairs: 3 + 3
  REQUIRE(prototype.mesh.normals.size() == prototype.mesh.positions.size());
  CHECK(prototype.mesh.normals[prototype.mesh.indices[0]] == glm::vec3(0, 0, 1));
  CHECK(prototype.mesh.normals[prototype.mesh.indices[3]] == glm::vec3(1, 0, 0));
}

TEST_CASE("bad OBJ files throw with the path in the message", "[mesh_loader]") {
  const ScratchDirectory directory;
  struct Row {
    const char* name;
    const char* text;  // null: do not create the file
    const char* reason;
  };
  const Row table[] = {
      {"missing.obj", nullptr, "no such file"},
      {"empty.obj", "", "no triangles"},
      {"points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no triangles"},
      {"dangling.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "vertex"},
      {"bad_normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//5\n", "normal"},
      {"infinite.obj", "v 0 0 0\nv 1e400 0 0\nv 0 1 0\nf 1 2 3\n", "finite"},
  };
  for (const Row& row : table) {
    INFO(row.name);
    const std::string path = directory.file(row.name);
    if (row.text != nullptr) write_text(path, row.text);
    CHECK_THROWS_AS(load_obj_mesh(path), std::runtime_error);
    CHECK_THROWS_WITH(load_obj_mesh(path), Catch::StartsWith(path + ": ") && Catch::Contains(row.reason));
  }
}
