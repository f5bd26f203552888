// What the exported asset holds besides motion: tessellations whose silhouettes stay within half a
// pixel (measured here on the written triangles against the true sphere and cylinder, magnified by
// the camera at each frame), the hierarchy with pivots, camera, lights with their unit mapping,
// materials, the notes about what glTF cannot hold, and the refusals.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include <fmt/core.h>

#include "export_test_scenes.h"
#include "gltf_reading.h"
#include "pace/base/input_error.h"
#include "pace/export/gltf_export.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/scene/scene_loader.h"

using namespace pace;

namespace {

glm::dvec3 vertex(const std::vector<double>& positions, std::uint32_t i) {
  return {positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]};
}

// Distance from the origin to triangle abc: the foot of the perpendicular when it falls inside,
// otherwise the nearest point on an edge.
double origin_distance(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
  const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
  const glm::dvec3 foot = glm::dot(a, n) * n;
  const auto inside_edge = [&](glm::dvec3 p, glm::dvec3 q) { return glm::dot(glm::cross(q - p, foot - p), n) >= 0.0; };
  if (inside_edge(a, b) && inside_edge(b, c) && inside_edge(c, a)) return glm::length(foot);
  const auto segment = [](glm::dvec3 p, glm::dvec3 q) {
    const double s = std::clamp(glm::dot(-p, q - p) / glm::dot(q - p, q - p), 0.0, 1.0);
    return glm::length(p + s * (q - p));
  };
  return std::min({segment(a, b), segment(b, c), segment(c, a)});
}

// How far inside the true shape the written triangles reach, in object units.
double mesh_depth(const tinygltf::Model& model, const std::string& name, const scene::ShapeSpec& shape) {
  const tinygltf::Primitive& primitive =
      model.meshes[static_cast<std::size_t>(model.nodes[static_cast<std::size_t>(test::mesh_node(model, name))].mesh)]
          .primitives.at(0);
  const std::vector<double> positions = test::accessor_floats(model, primitive.attributes.at("POSITION"));
  const std::vector<std::uint32_t> indices = test::accessor_indices(model, primitive.indices);
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < indices.size(); t += 3) {
    const glm::dvec3 a = vertex(positions, indices[t]), b = vertex(positions, indices[t + 1]),
                     c = vertex(positions, indices[t + 2]);
    if (shape.kind == scene::ShapeSpec::Kind::sphere) {
      least = std::min(least, origin_distance(a, b, c));
    } else {
      // Side faces are vertical: their plane's distance from the y axis; caps are exact.
      const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
      if (std::abs(n.y) > 0.5) continue;
      least = std::min(least, std::abs(glm::dot(glm::dvec3(a.x, 0, a.z), n)));
    }
  }
  return shape.radius - least;
}

// The largest singular value of the linear part, by power iteration on AᵀA.
double largest_stretch(const glm::dmat4& m) {
  const glm::dmat3 a(m);
  const glm::dmat3 ata = glm::transpose(a) * a;
  glm::dvec3 v(0.57, 0.61, 0.55);
  for (int i = 0; i < 200; ++i) v = glm::normalize(ata * v);
  return std::sqrt(glm::length(ata * v));
}

// Pixels per unit of an object's own space at its nearest point, frame t: the stretch times the
// perspective magnification f / depth, and sec φ for the widest ray in the frame.
double pixels_per_unit(const scene::Scene& scene, std::size_t object, double bounding_radius, double t) {
  const glm::dmat4 world = scene::world_transforms(scene, t)[object];
  const world::CameraPose pose = scene::camera_pose(scene, t);
  const double stretch = largest_stretch(world);
  if (pose.projection == world::CameraPose::Projection::orthographic)
    return stretch * scene.image.height / pose.view_height;
  const double half = std::tan(pose.fov_y_degrees * std::numbers::pi / 360.0);
  const double aspect = static_cast<double>(scene.image.width) / scene.image.height;
  const double depth = glm::dot(glm::dvec3(world[3]) - pose.position, glm::normalize(pose.look_at - pose.position)) -
                       stretch * bounding_radius;
  const double widest_secant = std::sqrt(1.0 + half * half * (1.0 + aspect * aspect));
  return stretch * (0.5 * scene.image.height / half) * widest_secant / depth;
}

void check_silhouettes(const scene::Scene& scene) {
  const tinygltf::Model model = test::read_gltf(exporter::export_gltf(scene, exporter::GltfContainer::binary).bytes);
  int checked = 0;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const scene::ShapeSpec& shape = scene.objects[i].shape;
    if (shape.kind != scene::ShapeSpec::Kind::sphere && shape.kind != scene::ShapeSpec::Kind::cylinder) continue;
    const double depth = mesh_depth(model, scene.objects[i].name, shape);
    const double bounding =
        shape.kind == scene::ShapeSpec::Kind::sphere ? shape.radius : std::hypot(shape.radius, 0.5 * shape.height);
    double worst = 0.0;
    for (int frame = scene.frame_start; frame <= scene.frame_end; ++frame)
      worst = std::max(worst, depth * pixels_per_unit(scene, i, bounding, frame));
    INFO(scene.objects[i].name << ": mesh depth " << depth << ", worst silhouette error " << worst << " px");
    CHECK(depth > 0.0);
    CHECK(worst <= exporter::silhouette_tolerance_pixels);
    // Not needlessly fine: halving the sagitta budget would not have been necessary.
    CHECK(worst >= 0.1 * exporter::silhouette_tolerance_pixels);
    ++checked;
  }
  CHECK(checked > 0);
}

const tinygltf::Node& named(const tinygltf::Model& model, const std::string& name) {
  return model.nodes[static_cast<std::size_t>(test::node_named(model, name))];
}

}  // namespace

TEST_CASE("spheres and cylinders keep their silhouettes within half a pixel on every frame", "[export][tessellation]") {
  check_silhouettes(test::export_test_scene("features.json"));
  check_silhouettes(scene::load_scene(fmt::format("{}/scenes/preview.json", PACE_SOURCE_DIR)));
  check_silhouettes(scene::load_scene(fmt::format("{}/scenes/ball_parametric_top.json", PACE_SOURCE_DIR)));
}

TEST_CASE("a sphere seen larger is tessellated finer", "[export][tessellation]") {
  const auto triangles = [](double distance) {
    const std::string text = fmt::format(
        R"({{"frames": {{"start": 1, "end": 1}}, "image": {{"width": 640, "height": 360}},
            "camera": {{"projection": "perspective", "position": [0, 0, {}], "look_at": [0, 0, 0]}},
            "objects": [{{"name": "ball", "shape": "sphere", "radius": 1}}]}})",
        distance);
    return exporter::export_gltf(scene::parse_scene(text, "ball.json"), exporter::GltfContainer::binary).triangles;
  };
  CHECK(triangles(3.0) > 4 * triangles(60.0));
}

TEST_CASE("hierarchy, pivots, camera, lights and materials are written as glTF has them", "[export]") {
  const scene::Scene scene = test::export_test_scene("features.json");
  const exporter::GltfExport exported = exporter::export_gltf(scene, exporter::GltfContainer::text);
  const tinygltf::Model model = test::read_gltf(exported.bytes);
  // arm: a TRS node under base's, its pivot a child translated by −pivot holding mesh and children.
  const int arm = test::node_named(model, "arm");
  const tinygltf::Node& pivot = named(model, "arm/pivot");
  CHECK(pivot.translation == std::vector<double>{0, 1, 0});
  CHECK(pivot.mesh >= 0);
  CHECK(std::find(pivot.children.begin(), pivot.children.end(), test::node_named(model, "hand")) !=
        pivot.children.end());
  CHECK(std::find(named(model, "base").children.begin(), named(model, "base").children.end(), arm) !=
        named(model, "base").children.end());
  CHECK(model.scenes.at(static_cast<std::size_t>(model.defaultScene)).nodes.size() == 6);  // 3 roots, camera, 2 lights

  const tinygltf::Camera& camera = model.cameras.at(static_cast<std::size_t>(named(model, "camera").camera));
  CHECK(camera.type == "perspective");
  CHECK(camera.perspective.yfov == Approx(40.0 * std::numbers::pi / 180.0));
  CHECK(camera.perspective.aspectRatio == Approx(320.0 / 180.0));
  CHECK(camera.perspective.znear > 0.0);
  CHECK(camera.perspective.zfar > 20.0);

  // Lights: intensity × π; a colour above 1 moves its excess into the intensity.
  REQUIRE(model.lights.size() == 2);
  CHECK(model.lights[0].type == "directional");
  CHECK(model.lights[0].intensity == Approx(1.5 * std::numbers::pi));
  CHECK(model.lights[1].type == "point");
  CHECK(model.lights[1].intensity == Approx(6.0 * std::numbers::pi));
  CHECK(model.lights[1].color == std::vector<double>{1.0, 0.5, 0.25});
  CHECK(std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), "KHR_lights_punctual") !=
        model.extensionsUsed.end());
  // The directional light's node turns its −Z onto the light's direction.
  const tinygltf::Node& sun = named(model, "light 0");
  const glm::dquat q(sun.rotation[3], sun.rotation[0], sun.rotation[1], sun.rotation[2]);
  const glm::dvec3 shines = glm::mat3_cast(q) * glm::dvec3(0, 0, -1);
  CHECK(glm::length(shines - glm::normalize(glm::dvec3(-1, -2, -1))) <= 1e-12);
  const tinygltf::Node& bulb = named(model, "light 1");
  CHECK(bulb.translation == std::vector<double>{2, 4, 2});

  // Materials: the object's colour at the first frame, Lambert-like, two-sided.
  const tinygltf::Material& arm_material = model.materials.at(
      static_cast<std::size_t>(model.meshes[static_cast<std::size_t>(pivot.mesh)].primitives[0].material));
  CHECK(arm_material.pbrMetallicRoughness.baseColorFactor == std::vector<double>{1, 0, 0, 1});
  CHECK(arm_material.pbrMetallicRoughness.metallicFactor == 0.0);
  CHECK(arm_material.doubleSided);

  // What glTF cannot hold is said, once each.
  REQUIRE(exported.notes.size() == 2);
  CHECK_THAT(exported.notes[0], Catch::Contains("/objects/1 (arm): its colour is animated"));
  CHECK_THAT(exported.notes[1], Catch::Contains("/lights/2: an ambient light"));
  const tinygltf::Value& extras = model.scenes[0].extras.Get("pace");
  CHECK(extras.Get("fps").GetNumberAsDouble() == 24.0);
  CHECK(extras.Get("ambient").Get(0).GetNumberAsDouble() == Approx(0.1));
}

TEST_CASE("a one-frame scene is its pose at that frame, without keys", "[export]") {
  const scene::Scene scene = test::export_test_scene("one_frame.json");
  const tinygltf::Model model = test::read_gltf(exporter::export_gltf(scene, exporter::GltfContainer::binary).bytes);
  CHECK(model.animations.empty());
  const glm::dvec3 expected = scene::evaluate_point(scene, scene.objects[0].position, 5.0);
  REQUIRE(named(model, "b").translation.size() == 3);
  CHECK(named(model, "b").translation[0] == Approx(expected.x));
}

TEST_CASE("output names and cameras that cannot be exported are refused", "[export]") {
  CHECK(exporter::gltf_container_for("a/b.GLB") == exporter::GltfContainer::binary);
  CHECK(exporter::gltf_container_for("b.gltf") == exporter::GltfContainer::text);
  CHECK_THROWS_AS(exporter::gltf_container_for("b.obj"), base::InputError);
  CHECK_THROWS_WITH(exporter::gltf_container_for("out"), Catch::Contains("expected a .gltf or .glb"));
  // A camera that passes through the point it looks at has no orientation there (the loader
  // refuses such files; a scene built in code can still have one).
  scene::Scene scene;
  scene.file = "through.json";
  scene.frame_start = 1;
  scene.frame_end = 3;
  scene.camera.position = anim::Vec3Channel(
      anim::ScalarChannel(0.0), anim::ScalarChannel(0.0),
      anim::ScalarChannel(anim::Curve::from_values(std::vector{1.0, 3.0}, std::vector{2.0, -2.0},
                                                   anim::SlopeRule::linear, anim::Interpolation::linear)));
  scene.camera.look_at = glm::dvec3(0.0);
  CHECK_THROWS_WITH(exporter::export_gltf(scene, exporter::GltfContainer::binary),
                    Catch::Contains("through.json: /camera: at frame 2"));
}
