#pragma once
// `pace retime`: a glTF node's motion retimed by distance (docs/gltf-export.md, "pace retime").
// The node's trajectory x(τ) (its origin in world space; in node scope, in its parent's space when
// an ancestor is animated) is measured by anim's arc length; the timing gives the distance s(t);
// the warp w(t) = τ(s(t)) runs over the same frames [A, B]. Every channel of the node (and of its
// descendants, with_children; in animation scope, every channel of the animations that move it)
// becomes c(w(t)), keyed as CUBICSPLINE at every frame with the chain rule's tangents (STEP stays
// STEP at the warped key times). The rest of the file is kept as tinygltf read it; the output holds
// everything in one file (.glb, or .gltf with data: URIs).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pace/anim/distance_timing.h"
#include "pace/export/gltf_export.h"
#include "pace/gltf/gltf_asset.h"
#include "pace/scene/asset_scene.h"

namespace pace::exporter {

// A timing by distance before its interval is known (the interval is the retimed frames [A, B]).
struct RetimeTiming {
  anim::DistanceTimingKind kind = anim::DistanceTimingKind::constant_speed;
  double ease_in = anim::default_ease_fraction;   // acceleration ease: fraction of [A, B] speeding up
  double ease_out = anim::default_ease_fraction;  // acceleration ease: fraction of [A, B] slowing down
  // distance_curve: (frame, fraction of the length) knots; the first at A, the last at B.
  std::vector<anim::DistanceKnot> knots;
};

// Which motion the warp is measured on and applied to (`pace retime --scope`).
enum class RetimeScope {
  // As node, but refused (InputError pointing to --scope animation) when retiming the node's own
  // channels cannot change its world speed: an ancestor moves it and its own translation is still
  // (here), or the world steps come out no nearer the timing (measure::retime_with_figures).
  unspecified,
  // The node's own channels (and its subtree's, with_children); its path in its parent's space
  // when an ancestor moves it.
  node,
  // Its world path (every animated ancestor's channels composed); every channel of each played
  // animation that moves the node (its own or an ancestor's) follows the warp, so the clip keeps its
  // internal timing.
  animation,
};

// The words of `--scope` (and of the Python module and the Blender add-on): "node", "animation".
std::string_view retime_scope_name(RetimeScope scope) noexcept;
// The scope a word names; none for another word (and for unspecified, which has no word).
std::optional<RetimeScope> retime_scope_named(std::string_view name) noexcept;

// What a refusal of the unspecified scope suggests instead (one phrase, for every message that says it).
inline constexpr std::string_view animation_scope_hint =
    "retime with --scope animation (the warp from its world path, followed by every channel of the animations "
    "that move it)";

struct RetimeRequest {
  std::string input;                           // a .gltf or .glb file
  std::string node;                            // a node's object name (docs/gltf.md, "Names")
  std::string animation;                       // as `--animation`: a name, else an index; empty: every animation
  double fps = scene::default_asset_fps;       // frame n is t = n / fps seconds
  std::optional<int> first_frame, last_frame;  // default: the node's animated range
  RetimeTiming timing;
  bool with_children = false;
  RetimeScope scope = RetimeScope::unspecified;
};

struct RetimeResult {
  std::vector<unsigned char> bytes;  // the whole output file
  std::vector<std::string> notes;    // one line each (an animated ancestor, a STEP translation, ...)
  std::size_t node = 0;              // the node's index in /nodes
  std::string node_name;             // its object name
  int first_frame = 0, last_frame = 0;
  int channels = 0;                       // channels retimed
  int keys = 0;                           // keys written over all of them
  double length = 0;                      // of the trajectory the warp measured, in the asset's units
  RetimeScope scope = RetimeScope::node;  // as retimed: node or animation
  // Node scope under an animated ancestor (named here): the warp was measured in the parent's space,
  // so the node's world speed need not follow the timing.
  std::optional<std::string> moving_ancestor;
  anim::DistanceTiming timing;  // the timing the warp followed, over [first_frame, last_frame]
  // The input as pace's loader read it (the one read serves the retime and the caller's measures of
  // it: a Scene through scene_from_asset, as `pace speed` sees the file).
  gltf::Asset input;
};

// Reads (once), retimes and serialises. Throws InputError (gltf::AssetError naming the file and the JSON
// pointer, or the option) for an unknown node (with a "did you mean"), a node no played channel
// animates (in animation scope: neither it nor an ancestor), frames outside the allowed range, a
// timing that does not fit the frames, a trajectory that does not move (unspecified scope, under a
// moving ancestor: pointing to --scope animation); and whatever the glTF loader refuses.
RetimeResult retime_gltf(const RetimeRequest& request, GltfContainer container);

}  // namespace pace::exporter
