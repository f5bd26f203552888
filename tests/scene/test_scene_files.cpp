// scene_input_files: what `pace serve` watches.
#include <catch2/catch.hpp>

#include "pace/scene/scene_files.h"

using namespace pace::image;
using namespace pace::world;
using namespace pace::scene;

TEST_CASE("a scene is made of its file and each mesh it names, once", "[scene_files]") {
  Scene scene;
  scene.file = "/s/scene.json";
  const auto object = [](ShapeSpec::Kind kind, const std::string& file) {
    SceneObject o;
    o.shape.kind = kind;
    o.shape.mesh_file = file;
    return o;
  };
  scene.objects = {object(ShapeSpec::Kind::sphere, ""), object(ShapeSpec::Kind::mesh, "/s/meshes/a.obj"),
                   object(ShapeSpec::Kind::mesh, "/s/meshes/b.obj"), object(ShapeSpec::Kind::mesh, "/s/meshes/a.obj")};
  CHECK(scene_input_files(scene) == std::vector<std::string>{"/s/scene.json", "/s/meshes/a.obj", "/s/meshes/b.obj"});
}
