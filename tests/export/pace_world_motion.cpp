// pace's own motion of a scene, for comparison with players of its glTF export: per frame the world
// position and rotation of every node pace export writes — each object (its pivot's world
// position), its "<name>/pivot" node where it has a pivot, and the camera — and the morph weights
// of asset meshes with morph targets, as JSON:
//   {"frames": [n...], "nodes": {"name": [{"frame", "position": [x,y,z], "rotation": [x,y,z,w],
//                                          "weights"?: [w...]}]}}
// Rotations are the world matrix's columns normalised, as a unit quaternion with w ≥ 0.
//   pace_world_motion SCENE.json|ASSET.glb [--fps F] [--animation NAME|INDEX]   (as pace export's)
#include <cstdio>
#include <exception>
#include <map>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "pace/scene/scene_evaluator.h"
#include "pace/scene/scene_loader.h"

namespace {

nlohmann::json sample(int frame, glm::dvec3 position, glm::dmat3 basis) {
  for (int c = 0; c < 3; ++c) basis[c] = glm::normalize(basis[c]);
  if (glm::determinant(basis) < 0.0) basis[0] = -basis[0];
  glm::dquat q = glm::quat_cast(basis);
  if (q.w < 0.0) q = -q;
  return {{"frame", frame}, {"position", {position.x, position.y, position.z}}, {"rotation", {q.x, q.y, q.z, q.w}}};
}

}  // namespace

int main(int argc, char** argv) {
  pace::scene::AssetOptions asset;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    if (option == "--fps")
      asset.fps = std::stod(argv[i + 1]);
    else if (option == "--animation")
      asset.animation = argv[i + 1];
    else
      argc = 0;  // usage below
  }
  if (argc < 2 || argc % 2 != 0) {
    std::fprintf(stderr, "usage: pace_world_motion SCENE.json|ASSET [--fps F] [--animation NAME|INDEX]\n");
    return 2;
  }
  try {
    const pace::scene::Scene scene = pace::scene::load_scene(argv[1], asset);
    nlohmann::json nodes = nlohmann::json::object();
    nlohmann::json frames = nlohmann::json::array();
    for (int frame = scene.frame_start; frame <= scene.frame_end; ++frame) {
      frames.push_back(frame);
      const std::vector<glm::dmat4> world = pace::scene::world_transforms(scene, frame);
      for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const pace::scene::SceneObject& object = scene.objects[i];
        // The object's node sits at its pivot; the pivot node, below it, at world × origin.
        const glm::dvec3 pivot = glm::dvec3(world[i] * glm::dvec4(object.pivot, 1.0));
        nlohmann::json at = sample(frame, pivot, glm::dmat3(world[i]));
        if (const std::vector<double> weights = pace::scene::morph_weights(scene, i, frame); !weights.empty())
          at["weights"] = weights;
        nodes[object.name].push_back(std::move(at));
        if (object.pivot != glm::dvec3(0.0))
          nodes[object.name + "/pivot"].push_back(sample(frame, glm::dvec3(world[i][3]), glm::dmat3(world[i])));
      }
      const pace::world::CameraPose pose = pace::scene::camera_pose(scene, frame);
      const glm::dvec3 forward = glm::normalize(pose.look_at - pose.position);
      const glm::dvec3 right = glm::normalize(glm::cross(forward, pose.up));
      nodes["camera"].push_back(sample(frame, pose.position, glm::dmat3(right, glm::cross(right, forward), -forward)));
    }
    std::printf("%s\n", nlohmann::json{{"frames", frames}, {"nodes", nodes}}.dump().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pace_world_motion: %s\n", e.what());
    return 2;
  }
  return 0;
}
