#pragma once
// The passes beside the beauty (pace/image/aov.h), per packet: each sample that hits adds its
// depth, shading normal and motion vector; each pixel gets the mean over its samples that hit.

#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "crypto_film.h"
#include "pace/image/aov.h"
#include "pace/image/image.h"
#include "pace/trace/frame_passes.h"
#include "pace/world/camera.h"
#include "ray_packet.h"
#include "surface.h"

namespace pace::trace {

// Where one instance's surface points go by the next frame.
struct InstanceMotion {
  bool in_next_frame = false;
  bool moving = false;   // transform_close differs from transform_open (motion blur)
  glm::dmat4 open{1.0};  // this frame's transforms, object to world
  glm::dmat4 close{1.0};
  glm::dmat4 inverse_open{1.0};
  glm::dmat4 next{1.0};                                   // the next frame's transform_open
  const world::TriangleMesh* mesh = nullptr;              // for its indices; null for spheres
  const std::vector<glm::vec3>* next_vertices = nullptr;  // a deforming mesh's vertices next frame
};

// Where one instance's material IDs are (CryptoMaterial, material_mattes.h).
struct InstanceMaterials {
  const std::vector<std::uint32_t>* triangle_materials = nullptr;  // empty: material 0 everywhere
  const std::vector<float>* ids = nullptr;                         // per material; empty: in no matte
};

struct AovContext {
  image::AovSelection selection;
  int channels = 0;                                  // floats per pixel in Image::aovs
  int plain_channels = 0;                            // those before Cryptomatte's: depth, normal, motion
  int samples = 1;                                   // per pixel
  const std::vector<float>* object_ids = nullptr;    // Cryptomatte: per instance (FramePasses)
  std::vector<std::vector<float>> material_ids;      // CryptoMaterial: per prototype, per material
  std::vector<InstanceMaterials> materials;          // CryptoMaterial: per instance; empty: no layer
  std::optional<world::Camera> camera, next_camera;  // motion: this frame's and the next's
  std::vector<InstanceMotion> instances;             // motion: by instance geometry ID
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
