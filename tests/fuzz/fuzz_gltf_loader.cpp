// libFuzzer target: parse_gltf on arbitrary bytes (GLB or JSON, no file read beside them), the asset
// made a scene, its prototypes built and every frame described. An AssetError (any InputError) is
// the loader doing its job; any other exception escaping is a bug, and so is a read past a buffer
// (AddressSanitizer), a prototype the renderer would refuse (an index past the vertices, arrays of
// the wrong length), or a NaN or infinity in what a frame hands the renderer.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "pace/base/input_error.h"
#include "pace/gltf/gltf_loader.h"
#include "pace/scene/asset_scene.h"
#include "pace/scene/scene_evaluator.h"

namespace {

namespace base = pace::base;
namespace world = pace::world;
namespace scene = pace::scene;

[[noreturn]] void fail(const std::string& what, double frame) {
  std::fprintf(stderr, "fuzz property violated: %s at frame %.17g\n", what.c_str(), frame);
  std::abort();
}

template <class Vector>
bool finite(const Vector& v) {
  for (int i = 0; i < Vector::length(); ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

bool finite(const glm::dmat4& m) { return finite(m[0]) && finite(m[1]) && finite(m[2]) && finite(m[3]); }

void check_prototype(const world::Prototype& prototype) {
  if (prototype.kind != world::Prototype::Kind::mesh) return;
  const world::TriangleMesh& mesh = prototype.mesh;
  const std::size_t vertices = mesh.positions.size();
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) fail(prototype.name + ": no whole triangles", 0);
  for (const std::uint32_t index : mesh.indices)
    if (index >= vertices) fail(prototype.name + ": an index past the vertices", 0);
  for (const glm::vec3& p : mesh.positions)
    if (!finite(p)) fail(prototype.name + ": a vertex is not finite", 0);
  const auto per_vertex = [&](std::size_t count, const char* what) {
    if (count != 0 && count != vertices) fail(prototype.name + ": " + what + " count differs from the vertices", 0);
  };
  per_vertex(mesh.normals.size(), "normal");
  per_vertex(mesh.texcoords.size(), "texture coordinate");
  per_vertex(mesh.colors.size(), "colour");
  if (!mesh.triangle_materials.empty() && mesh.triangle_materials.size() != mesh.indices.size() / 3)
    fail(prototype.name + ": triangle materials count", 0);
  for (const std::uint32_t material : mesh.triangle_materials)
    if (material >= prototype.materials.size()) fail(prototype.name + ": a material past the materials", 0);
}

void check_frame(const scene::Scene& scene, const scene::ScenePrototypes& prototypes, double t) {
  const world::FrameDescription frame = scene::describe_frame(scene, prototypes, t, scene.shutter);
  if (!finite(frame.camera.position) || !finite(frame.camera.look_at) || !finite(frame.camera.up))
    fail("the camera is not finite", t);
  for (const world::Light& light : frame.lights)
    if (!finite(light.position) || !finite(light.direction) || !std::isfinite(light.intensity))
      fail("a light is not finite", t);
  for (const world::Instance& instance : frame.instances)
    if (!finite(instance.transform_open) || !finite(instance.transform_close)) fail("a transform is not finite", t);
  for (const world::DeformedMesh& deformed : frame.deformed) {
    const world::Prototype& prototype = prototypes.prototypes.at(deformed.prototype);
    if (!prototype.deforming) fail("vertices for a rigid prototype", t);
    if (deformed.positions.size() != prototype.mesh.positions.size() ||
        deformed.normals.size() != prototype.mesh.normals.size())
      fail("deformed vertex counts differ from the prototype's", t);
    for (const glm::vec3& p : deformed.positions)
      if (!finite(p)) fail("a deformed vertex is not finite", t);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pace::gltf::LoadOptions options;
  options.read_external_files = false;
  scene::Scene scene;
  try {
    scene = scene::scene_from_asset(pace::gltf::parse_gltf(std::span(data, size), "fuzz.gltf", options), {});
  } catch (const base::InputError& error) {
    // PACE_FUZZ_DUMP=1: say why an input was rejected, to check what the corpus reaches.
    if (std::getenv("PACE_FUZZ_DUMP")) std::fprintf(stderr, "rejected: %s\n", error.what());
    return 0;
  }
  if (std::getenv("PACE_FUZZ_DUMP")) std::fprintf(stderr, "loaded: %zu objects\n", scene.objects.size());
  const scene::ScenePrototypes prototypes = scene::build_prototypes(scene);
  for (const world::Prototype& prototype : prototypes.prototypes) check_prototype(prototype);
  const double start = scene.frame_start, end = scene.frame_end;
  for (const double t : {start, end, 0.5 * (start + end), start - 1.0, end + 0.25}) check_frame(scene, prototypes, t);
  return 0;
}
