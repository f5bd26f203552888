#pragma once
// A glTF node's origin as its animated ancestors carry it (pace retime --scope animation,
// docs/gltf-export.md): x(τ) = L_0(τ) ⋯ L_{n−1}(τ) · t_n(τ), L_k the local matrix T R S of the k-th
// node from the root (its animated properties where a played channel moves them, its static ones
// elsewhere), t_n the node's own translation; and its exact velocity by the product rule,
// x′ = Σ_k L_0 ⋯ L_k′ ⋯ L_{n−1} · t_n + L_0 ⋯ L_{n−1} · t_n′, from anim's one-sided derivatives.
// Times are frames (the loader's), positions the asset's units.

#include <cstddef>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "pace/anim/side.h"
#include "pace/gltf/gltf_asset.h"

namespace pace::exporter {

// A channel's key times (frames), as the file has them.
std::vector<double> channel_key_times(const gltf::Channel& channel);

class WorldOrigin {
 public:
  // The chain from the asset's root down to `node`; `played` are the channels played, in the order
  // pace plays them (of two on one property, the later one shows). With `parent_space`, only the
  // node's own translation: its path relative to its parent.
  WorldOrigin(const gltf::Asset& asset, std::size_t node, std::span<const gltf::Channel* const> played,
              bool parent_space);

  [[nodiscard]] glm::dvec3 position(double tau) const noexcept;
  // dx/dτ, the one-sided limit from `side` where a channel's key makes it jump.
  [[nodiscard]] glm::dvec3 velocity(double tau, anim::Side side) const noexcept;
  // Every key time of the channels that move the origin (sorted, unique): where x′ may jump.
  [[nodiscard]] std::vector<double> key_times() const;
  // Whether any channel moves the origin at all.
  [[nodiscard]] bool animated() const noexcept;

 private:
  struct Level {
    glm::dmat4 rest{1.0};  // the node's static local matrix
    glm::dvec3 translation{0.0}, scale{1.0};
    glm::dquat rotation{1, 0, 0, 0};
    const gltf::Channel* moving_translation = nullptr;
    const gltf::Channel* moving_rotation = nullptr;
    const gltf::Channel* moving_scale = nullptr;
  };
  struct Transform {
    glm::dmat4 matrix{1.0};
    glm::dmat4 rate{0.0};  // d matrix / dτ
  };
  [[nodiscard]] static Transform local(const Level& level, double tau, anim::Side side) noexcept;
  [[nodiscard]] Transform chain(double tau, anim::Side side) const noexcept;

  std::vector<Level> levels_;  // root first; the last is the node itself
};

}  // namespace pace::exporter
