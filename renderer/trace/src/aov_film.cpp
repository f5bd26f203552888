#include "aov_film.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "camera_packet.h"
#include "pace/image/cryptomatte.h"
#include "pace/trace/material_mattes.h"
#include "vertex_interpolation.h"

namespace pace::trace {
namespace {

// The screen-space step, in pixels, of the surface point `world` of instance `motion` hit at shutter
// fraction `time`, from this frame to the next: the point in object space (for a deforming mesh,
// the same barycentric point on next frame's vertices) placed by each frame's transform and
// projected by each frame's camera. 0 where the point is behind either camera.
glm::dvec2 motion_of(const AovContext& context, const InstanceMotion& motion, glm::dvec3 world, std::uint32_t triangle,
                     float u, float v, float time) noexcept {
  if (!motion.in_next_frame || !context.next_camera) return glm::dvec2(0.0);
  // Embree interpolates instance matrices linearly over the shutter.
  const glm::dmat4 inverse = motion.moving
                                 ? glm::inverse(motion.open * (1.0 - time) + motion.close * static_cast<double>(time))
                                 : motion.inverse_open;
  const glm::dvec3 local = glm::dvec3(inverse * glm::dvec4(world, 1.0));
  const glm::dvec3 local_next =
      motion.next_vertices != nullptr
          ? glm::dvec3(at_barycentric(*motion.next_vertices, motion.mesh->indices, triangle, u, v))
          : local;
  const std::optional<glm::dvec2> here = context.camera->project(glm::dvec3(motion.open * glm::dvec4(local, 1.0)));
  const std::optional<glm::dvec2> there =
      context.next_camera->project(glm::dvec3(motion.next * glm::dvec4(local_next, 1.0)));
  if (!here || !there) return glm::dvec2(0.0);
  return *there - *here;
}

const std::vector<glm::vec3>* deformed_vertices(const world::FrameDescription& frame, std::uint32_t prototype) {
  for (const world::DeformedMesh& mesh : frame.deformed)
    if (mesh.prototype == prototype) return &mesh.positions;
  return nullptr;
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
  if (!selection.motion) return context;
  context.camera.emplace(frame.camera, width, height);
  const bool has_next = next != nullptr && next->next != nullptr;
  if (has_next) context.next_camera.emplace(next->next->camera, width, height);
  context.instances.resize(frame.instances.size());
  for (std::size_t i = 0; i < frame.instances.size(); ++i) {
    const world::Instance& instance = frame.instances[i];
    InstanceMotion& motion = context.instances[i];
    motion.open = instance.transform_open;
    motion.close = instance.transform_close;
    motion.moving = instance.transform_open != instance.transform_close;
    motion.inverse_open = glm::inverse(instance.transform_open);
    const world::Prototype& prototype = prototypes[instance.prototype];
    motion.mesh = prototype.kind == world::Prototype::Kind::mesh ? &prototype.mesh : nullptr;
    const int target = has_next && i < next->next_instance.size() ? next->next_instance[i] : -1;
    if (target < 0 || static_cast<std::size_t>(target) >= next->next->instances.size()) continue;
    const world::Instance& following = next->next->instances[static_cast<std::size_t>(target)];
    if (following.prototype != instance.prototype) continue;
    motion.in_next_frame = true;
    motion.next = following.transform_open;
    if (prototype.deforming) motion.next_vertices = deformed_vertices(*next->next, instance.prototype);
  }
  return context;
}

void add_aov_planes(const AovContext& context, image::Image& image) {
  image.aov_names = image::aov_channel_names(context.selection, !context.materials.empty());
  image.aovs.resize(static_cast<std::size_t>(context.channels) * static_cast<std::size_t>(image.width) *
                    static_cast<std::size_t>(image.height));
}

void PacketAovFilm::add(const AovContext& context, const RayHitPacket& packet, const SurfacePacket& surfaces,
                        bool first) noexcept {
  const image::AovSelection& selection = context.selection;
  LaneFloats values[max_channels];
  for (int i = 0; i < packet_size; ++i) {
    const bool hit = (surfaces.hits >> i) & 1u;
    int c = 0;
    if (selection.depth) values[c++][i] = hit ? packet.ray.tfar[i] : 0.0f;  // directions have unit view-axis length
    if (selection.normal) {
      values[c++][i] = hit ? surfaces.shading_x[i] : 0.0f;
      values[c++][i] = hit ? surfaces.shading_y[i] : 0.0f;
      values[c++][i] = hit ? surfaces.shading_z[i] : 0.0f;
    }
    if (selection.motion) {
      glm::dvec2 step(0.0);
      if (hit) {
        const glm::dvec3 world(surfaces.position_x[i], surfaces.position_y[i], surfaces.position_z[i]);
        step = motion_of(context, context.instances[packet.hit.instID[0][i]], world, packet.hit.primID[i],
                         packet.hit.u[i], packet.hit.v[i], packet.ray.time[i]);
      }
      values[c++][i] = static_cast<float>(step.x);
      values[c++][i] = static_cast<float>(step.y);
    }
  }
  for (int c = 0; c < context.plain_channels; ++c)
    for (int i = 0; i < packet_size; ++i) sum[c][i] = first ? values[c][i] : sum[c][i] + values[c][i];
  if (context.object_ids != nullptr) {
    LaneFloats ids;
    for (int i = 0; i < packet_size; ++i)
      ids[i] = (surfaces.hits >> i) & 1u ? (*context.object_ids)[packet.hit.instID[0][i]] : 0.0f;
    crypto.add(ids, surfaces.hits, first);
  }
  if (!context.materials.empty()) {
    LaneFloats ids;
    LaneMask with_material = 0;
    for (int i = 0; i < packet_size; ++i) {
      ids[i] = 0.0f;
      if (!((surfaces.hits >> i) & 1u)) continue;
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
  const int depth_channel = context.selection.depth ? 0 : -1;
  const auto channels = static_cast<std::size_t>(context.channels);
  for (int lane = 0; lane < packet_size; ++lane) {
    if (!((active >> lane) & 1u)) continue;
    const std::size_t pixel =
        static_cast<std::size_t>(y0 + lane_offsets.iy[lane]) * static_cast<std::size_t>(image.width) +
        static_cast<std::size_t>(x0 + lane_offsets.ix[lane]);
    float* target = &image.aovs[pixel * channels];
    if (context.object_ids != nullptr) crypto.write(lane, context.samples, target + context.plain_channels);
    if (!context.materials.empty()) {
      material_crypto.write(lane, context.samples, target + context.plain_channels + 2 * image::cryptomatte_ranks);
    }
    for (int c = 0; c < context.plain_channels; ++c) {
      if (covered[lane] == 0) {
        target[c] = c == depth_channel ? std::numeric_limits<float>::infinity() : 0.0f;
      } else {
        target[c] = sum[c][lane] / static_cast<float>(covered[lane]);
      }
    }
  }
}

}  // namespace pace::trace
