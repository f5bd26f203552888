#pragma once
// A scene as read from a scene file: settings, a camera, lights, and objects whose every
// moving property is an anim channel. scene_evaluator.h turns it into a FrameDescription
// for one frame; scene_loader.h reads it from JSON. Times are in frames throughout.

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include "pace/anim/channels.h"
#include "pace/anim/curve.h"
#include "pace/anim/position_motion.h"
#include "pace/anim/rotation.h"
#include "pace/anim/timing.h"
#include "pace/gltf/gltf_asset.h"
#include "pace/image/image_output.h"
#include "pace/world/frame_description.h"
#include "pace/world/render_limits.h"

namespace pace::scene {

struct ShapeSpec {
  // none: a transform alone (a glTF node without a mesh, the object that places an asset);
  // asset_mesh: a glTF mesh, Scene::meshes[asset_mesh].
  enum class Kind { sphere, box, plane, cylinder, mesh, none, asset_mesh };
  Kind kind = Kind::sphere;
  double radius = 0.5;            // sphere, cylinder; world units
  glm::dvec3 box_size{1, 1, 1};   // box: edge lengths along x, y, z
  glm::dvec2 plane_size{10, 10};  // plane: extent along x and z, in y = 0
  double height = 1;              // cylinder, along y
  std::string mesh_file;          // mesh: resolved against the scene file's directory
  std::size_t asset_mesh = 0;     // asset_mesh: index into Scene::meshes
  std::string asset_file;         // none: the glTF asset this object places (its nodes become its children)
};

// How an object's asset mesh changes shape each frame: a glTF skin and morph target weights.
struct Deformer {
  std::optional<std::size_t> skin;           // index into Scene::skins
  std::vector<anim::ScalarChannel> weights;  // one per morph target of the mesh (fixed or keyed)
};

// A glTF skin: vertices follow joints' world transforms times their inverse bind matrices.
struct SceneSkin {
  std::vector<std::size_t> joints;  // object indices
  std::vector<glm::dmat4> inverse_bind_matrices;
};

// A point that may move: fixed, keyed per axis and following a timing curve (x(u(t))),
// or along a path whose timing is by distance travelled (x(u(s(t)))).
using PointMotion = std::variant<glm::dvec3, anim::Vec3Channel, anim::PositionMotion>;

struct SceneObject {
  std::string name;
  ShapeSpec shape;
  std::optional<std::size_t> parent;           // index into Scene::objects; its transform is inherited
  glm::dvec3 pivot{0, 0, 0};                   // object space: rotation and scale happen about it
  PointMotion position = glm::dvec3{0, 0, 0};  // where the pivot goes, in the parent's space
  std::optional<anim::RotationChannel> rotation;
  anim::Vec3Channel scale{glm::dvec3{1, 1, 1}};
  anim::Vec3Channel color{glm::dvec3{0.8, 0.8, 0.8}};  // linear RGB
  // A fixed local transform (a glTF node's `matrix`) in place of pivot, position, rotation and scale.
  std::optional<glm::dmat4> matrix;
  std::optional<Deformer> deformer;  // asset meshes with a skin or morph targets
  bool from_asset = false;           // a glTF node (pace speed reports its world rotation too)
  bool animated = false;             // a glTF node an animation moves, or one below it: pace speed measures it
};

// A light placed and aimed by an object's world transform each frame: at its origin, shining down
// its −Z (KHR_lights_punctual).
struct NodeLight {
  world::Light light;
  std::size_t object = 0;
};

// Defaults are the renderer's own (CameraPose, render_limits.h), so a scene file that leaves a key
// out gets what the renderer would do.
struct SceneCamera {
  world::CameraPose::Projection projection = world::CameraPose{}.projection;
  PointMotion position = world::CameraPose{}.position;
  PointMotion look_at = world::CameraPose{}.look_at;
  glm::dvec3 up = world::CameraPose{}.up;
  double fov_y_degrees = world::CameraPose{}.fov_y_degrees;
  double view_height = world::CameraPose{}.view_height;
  // An object whose world transform places the camera instead of position and look_at: it looks
  // down the object's −Z with +Y up (a glTF camera node).
  std::optional<std::size_t> node;
  double near_clip = world::CameraPose{}.near_clip;  // world units along the view
  std::optional<double> aspect_ratio;                // width / height the camera was made for (glTF)
};

struct ImageSettings {
  int width = world::default_image_width;    // pixels
  int height = world::default_image_height;  // pixels
  int samples = world::default_samples;      // per pixel
};

struct Scene {
  std::string file;                 // where it was read from, for messages and metadata
  double fps = image::default_fps;  // pace/image/image_output.h
  int frame_start = 1;
  int frame_end = 48;
  ImageSettings image;
  double shutter = 0;  // motion blur interval in frames; 0: none
  glm::dvec3 background{0, 0, 0};
  SceneCamera camera;
  std::vector<world::Light> lights;
  std::vector<SceneObject> objects;
  // Named timing curves u(t): t in frames to the parameter u of the channels that follow them.
  // A channel whose timing name is empty follows the global timing, u = t.
  anim::TimingRegistry timings;
  // Object indices, every parent before its children (the loader rejects cycles).
  std::vector<std::size_t> evaluation_order;
  std::vector<NodeLight> node_lights;                     // besides `lights`
  std::vector<std::shared_ptr<const gltf::Mesh>> meshes;  // asset meshes (ShapeSpec::asset_mesh)
  std::vector<SceneSkin> skins;
  // A glTF asset read as a scene: frame n shows t = n / fps seconds (a scene file: t = 0 at
  // frame_start), and the image's aspect ratio is its camera's.
  bool from_asset = false;
  std::vector<std::string> warnings;  // each once, for the command to print
};

}  // namespace pace::scene
