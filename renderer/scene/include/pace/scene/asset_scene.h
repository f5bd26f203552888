#pragma once
// glTF assets as scenes: the asset's nodes become scene objects (docs/gltf.md), its animations
// their channels, its meshes prototypes, skins and morph weights deformers, camera and light nodes
// the scene's camera and lights. The scene model and evaluator are the ones scene files use.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "pace/gltf/gltf_asset.h"
#include "pace/scene/scene.h"

namespace pace::scene {

// What the command line chooses about an asset (`--camera`, `--animation`, `--fps`).
struct AssetOptions {
  std::string camera;         // a camera node's object name, else a camera's own name; empty: the first camera node
  std::string animation;      // an animation's name, else its index; empty: every animation at once
  std::optional<double> fps;  // frame n shows t = n / fps; default 24

  bool any() const noexcept { return !camera.empty() || !animation.empty() || fps.has_value(); }
};

inline constexpr double default_asset_fps = 24;

// The animations played: every one when `selection` is empty, else the one of that name, else (a
// whole number) the one of that index. Throws std::invalid_argument saying what the asset has.
std::vector<std::size_t> played_animations(const gltf::Asset& asset, const std::string& selection);

struct PlacedAsset {
  std::vector<std::optional<std::size_t>> node_objects;  // per node: its object, if in the asset's scene
  std::vector<std::size_t> camera_objects;               // objects of camera nodes, depth first in scene order
};

// Adds the nodes of the asset's scene to `scene` as objects named `prefix` + their object name
// (root nodes under `parent` when given), playing `animations`; its meshes and skins join the
// scene's, its lights the node lights when `with_lights`. Throws std::invalid_argument when an
// object name is taken, or a skin's joint is not in the asset's scene.
PlacedAsset place_asset(Scene& scene, const gltf::Asset& asset, const std::vector<std::size_t>& animations,
                        const std::string& prefix, std::optional<std::size_t> parent, bool with_lights);

// A scene of the asset alone, as `pace render ASSET` shows it: through its camera (or one framing
// the animated bounds), lit by its lights (or a key light and ambient), over the frame range of the
// animations played, at 640 pixels wide. Throws gltf::AssetError for a bad --camera or --animation
// or a camera that cannot see at some frame.
Scene scene_from_asset(const gltf::Asset& asset, const AssetOptions& options);

}  // namespace pace::scene
