#include "aov_film.h"

#include <bit>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>

#include "camera_packet.h"
#include "lane_math.h"
#include "pace/image/cryptomatte.h"
#include "pace/trace/material_mattes.h"

namespace pace::trace {
namespace {

// sum = value, or sum + value, lane by lane (SIMD), where the lane hit; lanes that missed add 0.
inline void add_where_hit(LaneFloats& sum, const float* value, const LaneInts& hit, bool first) noexcept {
  for (int i = 0; i < packet_size; ++i) {
    const float added = select_lane(hit[i], value[i], 0.0f);
    sum[i] = first ? added : sum[i] + added;
  }
}

}  // namespace

AovContext make_aov_context(const image::AovSelection& selection, const world::FrameDescription& frame,
                            const FramePasses* next, const std::vector<world::Prototype>& prototypes, int width,
                            int height, int samples) {
  AovContext context;
  context.selection = selection;
  const bool material_layer = selection.cryptomatte && !material_matte_names(prototypes).empty();
  context.channels = static_cast<int>(image::aov_channel_names(selection, material_layer).size());
  const int layers = selection.cryptomatte ? (material_layer ? 2 : 1) : 0;
  context.plain_channels = context.channels - layers * 2 * image::cryptomatte_ranks;
  // In aov_channel_names()'s order: Z; N.X, N.Y, N.Z; motion.X, motion.Y.
  int channel = 0;
  if (selection.depth) context.depth_channel = channel++;
  if (selection.normal) context.normal_channel = std::exchange(channel, channel + 3);
  if (selection.motion) context.motion_channel = std::exchange(channel, channel + 2);
  context.samples = samples;
  if (selection.cryptomatte) {
    if (next == nullptr || next->object_ids.size() != frame.instances.size()) {
      throw std::invalid_argument("the Cryptomatte pass needs an ID for every instance");
    }
    context.object_ids = &next->object_ids;
  }
  if (material_layer) {
    context.material_ids = material_matte_ids(prototypes);
    for (const world::Instance& instance : frame.instances) {
      context.materials.push_back(
          {&prototypes[instance.prototype].mesh.triangle_materials, &context.material_ids[instance.prototype]});
    }
  }
  if (selection.motion) context.motion = make_frame_motion(frame, next, prototypes, width, height);
  return context;
}

void add_aov_planes(const AovContext& context, image::Image& image) {
  image.aov_names = image::aov_channel_names(context.selection, !context.materials.empty());
  image.aovs.resize(static_cast<std::size_t>(context.channels) * static_cast<std::size_t>(image.width) *
                    static_cast<std::size_t>(image.height));
}

void PacketAovFilm::add(const AovContext& context, const RayHitPacket& packet, const SurfacePacket& surfaces,
                        bool first) noexcept {
  const LaneMask hits = surfaces.hits;
  // Directions have unit view-axis length, so the ray parameter is the depth.
  if (context.depth_channel >= 0) add_where_hit(sum[context.depth_channel], packet.ray.tfar, surfaces.hit, first);
  if (context.normal_channel >= 0) {
    add_where_hit(sum[context.normal_channel], surfaces.shading_x, surfaces.hit, first);
    add_where_hit(sum[context.normal_channel + 1], surfaces.shading_y, surfaces.hit, first);
    add_where_hit(sum[context.normal_channel + 2], surfaces.shading_z, surfaces.hit, first);
  }
  if (context.motion_channel >= 0) {
    alignas(64) LaneFloats step_x{}, step_y{};  // lanes that missed: 0
    for (LaneMask left = hits; left != 0; left &= left - 1) {
      const int i = std::countr_zero(left);
      const glm::dvec3 world(surfaces.position_x[i], surfaces.position_y[i], surfaces.position_z[i]);
      const glm::dvec2 step = motion_of(context.motion, context.motion.instances[packet.hit.instID[0][i]], world,
                                        packet.hit.primID[i], packet.hit.u[i], packet.hit.v[i], packet.ray.time[i]);
      step_x[i] = static_cast<float>(step.x);
      step_y[i] = static_cast<float>(step.y);
    }
    add_where_hit(sum[context.motion_channel], step_x, surfaces.hit, first);
    add_where_hit(sum[context.motion_channel + 1], step_y, surfaces.hit, first);
  }
  if (context.object_ids != nullptr) {
    LaneFloats ids;
    for (LaneMask left = hits; left != 0; left &= left - 1) {
      const int i = std::countr_zero(left);
      ids[i] = (*context.object_ids)[packet.hit.instID[0][i]];
    }
    crypto.add(ids, hits, first);
  }
  if (!context.materials.empty()) {
    LaneFloats ids;
    LaneMask with_material = 0;
    for (LaneMask left = hits; left != 0; left &= left - 1) {
      const int i = std::countr_zero(left);
      const InstanceMaterials& materials = context.materials[packet.hit.instID[0][i]];
      if (materials.ids->empty()) continue;
      const std::uint32_t material =
          materials.triangle_materials->empty() ? 0u : (*materials.triangle_materials)[packet.hit.primID[i]];
      ids[i] = (*materials.ids)[material];
      with_material |= LaneMask{1} << i;
    }
    material_crypto.add(ids, with_material, first);
  }
}

void PacketAovFilm::write(const AovContext& context, image::Image& image, int x0, int y0, LaneMask active,
                          const int* covered) const noexcept {
  const auto channels = static_cast<std::size_t>(context.channels);
  for (LaneMask left = active; left != 0; left &= left - 1) {
    const int lane = std::countr_zero(left);
    const std::size_t pixel =
        static_cast<std::size_t>(y0 + lane_offsets.iy[lane]) * static_cast<std::size_t>(image.width) +
        static_cast<std::size_t>(x0 + lane_offsets.ix[lane]);
    float* target = &image.aovs[pixel * channels];
    if (covered[lane] == 0) {
      for (int c = 0; c < context.plain_channels; ++c) target[c] = 0.0f;
      if (context.depth_channel >= 0) target[context.depth_channel] = std::numeric_limits<float>::infinity();
    } else {
      const auto count = static_cast<float>(covered[lane]);
      for (int c = 0; c < context.plain_channels; ++c) target[c] = sum[c][lane] / count;
    }
    if (context.object_ids != nullptr) crypto.write(lane, context.samples, target + context.plain_channels);
    if (!context.materials.empty()) {
      material_crypto.write(lane, context.samples, target + context.plain_channels + 2 * image::cryptomatte_ranks);
    }
  }
}

}  // namespace pace::trace
