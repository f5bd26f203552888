#pragma once
// Arbitrary output variables (AOVs): the passes a frame may carry beside its beauty (R, G, B, A),
// their names on the command line and their channel names in the EXR (docs/images.md).

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace pace::image {

// Which passes a render writes. Each adds its channels after R, G, B, A, 32-bit float, in the order
// of aov_channel_names().
struct AovSelection {
  bool depth = false;        // Z: distance along the view axis to the first hit, scene units; +inf where none
  bool normal = false;       // N.X, N.Y, N.Z: world-space shading normal, facing the viewer; 0 where none
  bool motion = false;       // motion.X, motion.Y: pixels to the next frame, x right, y down; 0 where none
  bool cryptomatte = false;  // CryptoObject00.R ... CryptoObject02.A: object ID mattes (cryptomatte.h), and
                             // CryptoMaterial00.R ... 02.A where the scene's meshes have materials

  [[nodiscard]] bool any() const noexcept { return depth || normal || motion || cryptomatte; }
  bool operator==(const AovSelection&) const = default;
};

// The pass names `--aov` takes, in the order they are written.
inline constexpr std::string_view aov_depth_name = "depth";
inline constexpr std::string_view aov_normal_name = "normal";
inline constexpr std::string_view aov_motion_name = "motion";
inline constexpr std::string_view aov_cryptomatte_name = "cryptomatte";

// "depth,normal,motion" (any subset, any order, no repeats) to a selection; throws base::InputError
// "--aov \"...\": unknown pass \"x\" (expected depth, normal or motion)" and the like.
AovSelection parse_aov_list(const std::string& list);

// The selection as `--aov` takes it ("depth,motion"); empty when nothing is selected.
std::string format_aov_list(const AovSelection& selection);

// The EXR channel names of the selection, in order: Z; N.X, N.Y, N.Z; motion.X, motion.Y;
// CryptoObject00.R/G/B/A, 01, 02; with `material_layer` (and cryptomatte) CryptoMaterial00 ... 02.
std::vector<std::string> aov_channel_names(const AovSelection& selection, bool material_layer = false);

}  // namespace pace::image
