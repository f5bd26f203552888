#pragma once
// The passes beside the beauty (pace/image/aov.h), per packet: each sample that hits adds its
// depth, shading normal and motion vector; each pixel gets the mean over its samples that hit.

#include <cstdint>
#include <vector>

#include "crypto_film.h"
#include "instance_motion.h"
#include "pace/image/aov.h"
#include "pace/image/image.h"
#include "pace/trace/frame_passes.h"
#include "ray_packet.h"
#include "surface.h"

namespace pace::trace {

// Where one instance's material IDs are (CryptoMaterial, material_mattes.h).
struct InstanceMaterials {
  const std::vector<std::uint32_t>* triangle_materials = nullptr;  // empty: material 0 everywhere
  const std::vector<float>* ids = nullptr;                         // per material; empty: in no matte
};

struct AovContext {
  image::AovSelection selection;
  int channels = 0;        // floats per pixel in Image::aovs
  int plain_channels = 0;  // those before Cryptomatte's: depth, normal, motion
  int depth_channel = -1, normal_channel = -1, motion_channel = -1;  // the first of each; -1: not selected
  int samples = 1;                                                   // per pixel
  const std::vector<float>* object_ids = nullptr;                    // Cryptomatte: per instance (FramePasses)
  std::vector<std::vector<float>> material_ids;                      // CryptoMaterial: per prototype, per material
  std::vector<InstanceMaterials> materials;                          // CryptoMaterial: per instance; empty: no layer
  FrameMotion motion;  // motion: the cameras and instances (instance_motion.h)
};

// The context for `frame`'s passes; `next` may be null (motion then 0 everywhere, and every
// object's Cryptomatte ID 0). Throws std::invalid_argument when Cryptomatte is asked for and
// `next` does not hold an ID per instance.
AovContext make_aov_context(const image::AovSelection& selection, const world::FrameDescription& frame,
                            const FramePasses* next, const std::vector<world::Prototype>& prototypes, int width,
                            int height, int samples);

// Gives `image` its pass channels (unset: every pixel is written by PacketAovFilm::write).
void add_aov_planes(const AovContext& context, image::Image& image);

// Whether the passes need the surfaces' positions and normals (SurfaceDetail::full).
[[nodiscard]] inline bool needs_surface_geometry(const AovContext& context) noexcept {
  return context.selection.normal || context.selection.motion;
}

struct alignas(64) PacketAovFilm {
  static constexpr int max_channels = 6;
  LaneFloats sum[max_channels];
  PacketCryptoFilm crypto;           // CryptoObject
  PacketCryptoFilm material_crypto;  // CryptoMaterial

  // Adds one sample of every lane (the first sample starts the sums); lanes without a hit add 0.
  void add(const AovContext& context, const RayHitPacket& packet, const SurfacePacket& surfaces, bool first) noexcept;
  // The means into the image's passes: `covered` samples hit in each lane; none: Z +inf, rest 0.
  void write(const AovContext& context, image::Image& image, int x0, int y0, LaneMask active,
             const int* covered) const noexcept;
};

}  // namespace pace::trace
