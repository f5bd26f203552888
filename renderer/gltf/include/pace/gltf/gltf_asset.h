#pragma once
// A glTF 2.0 file as pace reads it: validated, in pace's types and units, ready for the scene layer
// (pace_scene) to turn into scene objects. Indices are the file's own (`nodes[i]` is /nodes/i), so
// messages and names can point into the file. Key times are in frames (t_seconds · fps, the fps
// given to the loader). docs/gltf.md says what is read and what is refused.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "pace/anim/channels.h"
#include "pace/anim/quaternion_curve.h"
#include "pace/world/frame_description.h"

namespace pace::gltf {

// One morph target of a mesh: per-vertex displacements of the rest pose.
struct MorphTarget {
  std::vector<glm::vec3> positions;  // one per vertex (zeros when the target moves no position)
  std::vector<glm::vec3> normals;    // empty, or one per vertex
};

// Joint influences of every vertex: `influences` (joint, weight) slots each, four per
// JOINTS_n/WEIGHTS_n pair, weights as stored (they should sum to 1).
struct SkinWeights {
  int influences = 0;                 // 0: the mesh is not skinned
  std::vector<std::uint32_t> joints;  // vertex_count x influences: index into the skin's joints
  std::vector<float> weights;         // vertex_count x influences
};

// A glTF mesh, all its triangle primitives in one prototype (one material per primitive).
struct Mesh {
  world::Prototype rest;  // the rest pose; its mesh has normals, flat where the file had none
  std::vector<MorphTarget> targets;
  std::vector<double> default_weights;  // one per target (the mesh's `weights`, else 0)
  SkinWeights skin;
  std::string name;
};

struct Skin {
  std::vector<std::size_t> joints;                // node indices
  std::vector<glm::dmat4> inverse_bind_matrices;  // one per joint (identity where the file has none)
  std::string name;
};

struct Camera {
  world::CameraPose::Projection projection = world::CameraPose::Projection::perspective;
  double yfov_degrees = 40;            // perspective: full vertical field of view
  std::optional<double> aspect_ratio;  // perspective: width / height, when the file gives it
  double znear = 0;                    // distance to the near plane
  double xmag = 1, ymag = 1;           // orthographic: half the view's width and height
  std::string name;
};

// A KHR_lights_punctual light in pace's units (docs/gltf.md): its node places and aims it.
struct Light {
  world::Light light;  // type, colour, intensity, range, cone angles; position and direction unset
  std::string name;
};

struct Node {
  std::string name;         // as in the file (may be empty)
  std::string object_name;  // unique: `name`, or `name#index` where names repeat or are empty
  std::optional<std::size_t> parent;
  std::vector<std::size_t> children;
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1, 0, 0, 0};  // unit
  glm::dvec3 scale{1.0};
  std::optional<glm::dmat4> matrix;  // the node's `matrix` (then T, R and S are unused)
  std::optional<std::size_t> mesh, skin, camera, light;
  std::vector<double> weights;  // the node's own morph weights; empty: its mesh's defaults
};

enum class TargetPath { translation, rotation, scale, weights };

// One animation channel: a node property as anim curves, times in frames.
struct Channel {
  std::size_t node = 0;
  TargetPath path = TargetPath::translation;
  std::optional<anim::Vec3Channel> vector;  // translation, scale
  std::optional<anim::QuaternionCurve> rotation;
  std::vector<anim::ScalarChannel> weights;  // weights: one per morph target
  double start_frame = 0, end_frame = 0;     // first and last key
  std::string pointer;                       // "/animations/a/channels/c", for messages
};

struct Animation {
  std::string name;
  std::vector<Channel> channels;
  double start_frame = 0, end_frame = 0;  // over its channels
};

struct Asset {
  std::string file;
  double fps = 24;                                  // key times were converted with it
  std::vector<Node> nodes;                          // every node of the file
  std::vector<std::size_t> scene_nodes;             // the scene shown: its root nodes, in order
  std::vector<std::shared_ptr<const Mesh>> meshes;  // by mesh index; null for a mesh with no triangles
  std::vector<Skin> skins;
  std::vector<Camera> cameras;
  std::vector<Light> lights;  // KHR_lights_punctual, by index
  std::vector<Animation> animations;
  std::vector<std::string> warnings;  // each once, one line, for the command to print
};

}  // namespace pace::gltf
