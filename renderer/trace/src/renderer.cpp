#include "pace/trace/renderer.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <fmt/core.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>
#include <glm/gtc/constants.hpp>

#include "aov_film.h"
#include "deforming_meshes.h"
#include "embree_device.h"
#include "flush_denormals_observer.h"
#include "frame_context.h"
#include "instance_layer.h"
#include "material_shading.h"
#include "pace/world/camera.h"
#include "pace/world/finite.h"
#include "pace/world/render_limits.h"
#include "prototype_scene.h"
#include "sample_pattern.h"
#include "still_layer.h"
#include "tile_tracer.h"

namespace pace::trace {
namespace {

// Tiles are the unit of parallel work: small enough to balance, large enough that a 4x4 packet
// walk stays in cache. 16 measured as good as 32 and 64 and better than 8 (bench/README.md).
constexpr int tile_side = 16;

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

void validate_settings(const RenderSettings& settings) {
  if (settings.width <= 0 || settings.height <= 0) {
    throw std::invalid_argument(
        fmt::format("render settings: image size {}x{} must be positive", settings.width, settings.height));
  }
  if (settings.samples < 1 || settings.samples > world::max_samples) {
    throw std::invalid_argument(
        fmt::format("render settings: samples {} must be in 1..{}", settings.samples, world::max_samples));
  }
  if (settings.threads < 0) {
    throw std::invalid_argument(
        fmt::format("render settings: threads {} must be >= 0 (0 = all cores)", settings.threads));
  }
  if (!(settings.shutter >= 0.0) || !std::isfinite(settings.shutter)) {
    throw std::invalid_argument(fmt::format("render settings: shutter {} must be finite and >= 0", settings.shutter));
  }
}

void validate_lights(const std::vector<world::Light>& lights) {
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const world::Light& light = lights[i];
    if (!world::is_finite(light.color) || !std::isfinite(light.intensity)) {
      throw std::invalid_argument(fmt::format("light {}: colour and intensity must be finite", i));
    }
    if (light.type == world::Light::Type::directional &&
        (!world::is_finite(light.direction) || glm::length(light.direction) == 0.0)) {
      throw std::invalid_argument(fmt::format("light {}: directional light needs a finite non-zero direction", i));
    }
    const bool placed = light.type == world::Light::Type::point || light.type == world::Light::Type::spot;
    if (placed && !world::is_finite(light.position)) {
      throw std::invalid_argument(fmt::format("light {}: point and spot light positions must be finite", i));
    }
    if (placed && !(light.range >= 0.0 && std::isfinite(light.range))) {
      throw std::invalid_argument(fmt::format("light {}: range {} must be finite and >= 0", i, light.range));
    }
    if (light.type == world::Light::Type::spot &&
        (!world::is_finite(light.direction) || glm::length(light.direction) == 0.0 ||
         !(light.inner_cone_degrees >= 0.0) || !(light.inner_cone_degrees < light.outer_cone_degrees) ||
         !(light.outer_cone_degrees <= 90.0))) {
      throw std::invalid_argument(fmt::format(
          "light {}: a spot light needs a finite non-zero direction and cone angles 0 <= inner < outer <= 90", i));
    }
  }
}

// A point or spot light for shading: KHR_lights_punctual's range window and cone factors.
ShadowLight placed_light(const world::Light& light, glm::vec3 radiance) noexcept {
  ShadowLight placed;
  placed.is_point = true;
  placed.position = glm::vec3(light.position);
  placed.radiance = radiance;
  placed.inverse_range = light.range > 0.0 ? static_cast<float>(1.0 / light.range) : 0.0f;
  if (light.type == world::Light::Type::spot) {
    const double cos_inner = std::cos(glm::radians(light.inner_cone_degrees));
    const double cos_outer = std::cos(glm::radians(light.outer_cone_degrees));
    placed.is_spot = true;
    placed.spot_direction = glm::vec3(glm::normalize(light.direction));
    placed.cone_scale = static_cast<float>(1.0 / std::max(0.001, cos_inner - cos_outer));
    placed.cone_offset = static_cast<float>(-cos_outer) * placed.cone_scale;
  }
  return placed;
}

InstanceShading shading_of(const world::Instance& instance, const world::Prototype& prototype, bool interpolate_normals,
                           const PrototypeMaterials* materials, bool motion_blur) noexcept {
  InstanceShading shading;
  shading.mesh = prototype.kind == world::Prototype::Kind::mesh ? &prototype.mesh : nullptr;
  shading.interpolate_normals = interpolate_normals;
  shading.materials = materials;
  shading.albedo = glm::vec3(instance.color);
  if (materials == nullptr) shading.albedo *= PrototypeMaterials::constant_albedo(prototype);
  shading.linear_open = glm::mat3(glm::dmat3(instance.transform_open));
  shading.linear_close = glm::mat3(glm::dmat3(instance.transform_close));
  shading.normal_matrix = glm::mat3(glm::transpose(glm::inverse(glm::dmat3(instance.transform_open))));
  shading.moving = motion_blur && instance.transform_open != instance.transform_close;
  return shading;
}

// Ambient lights summed; directional, point and spot lights as the shading stage wants them.
void add_lights(const std::vector<world::Light>& lights, FrameContext& context) {
  for (const world::Light& light : lights) {
    const glm::vec3 radiance = glm::vec3(light.color * light.intensity);
    switch (light.type) {
      case world::Light::Type::ambient: context.ambient += radiance; break;
      case world::Light::Type::directional:
        context.shadow_lights.push_back(
            {false, glm::vec3(-glm::normalize(light.direction)), glm::vec3(0.0f), radiance});
        break;
      case world::Light::Type::point:
      case world::Light::Type::spot: context.shadow_lights.push_back(placed_light(light, radiance)); break;
    }
  }
}

}  // namespace

struct Renderer::Impl {
  Impl(std::vector<world::Prototype> prototypes_in, RenderSettings settings_in, image::AovSelection aovs_in)
      : settings(settings_in),
        aovs(aovs_in),
        prototypes(std::move(prototypes_in)),
        instances(device, settings.shutter > 0.0),
        still_layer(device),
        samples(settings.samples),
        arena(settings.threads == 0 ? tbb::task_arena::automatic : settings.threads),
        observer(arena) {
    // Inside the arena so that Embree's own TBB build tasks respect settings.threads too.
    prototype_scenes.reserve(prototypes.size());
    const FloatingPointModeGuard keep_callers_mode;
    arena.execute([&] {
      flush_denormals_on_this_thread();
      for (const world::Prototype& prototype : prototypes) {
        materials.push_back(PrototypeMaterials::prepare(prototype));
        prototype_scenes.push_back(build_prototype_scene(device, prototype, materials.back().get()));
        interpolate_normals.push_back(needs_normal_interpolation(prototype));
      }
    });
  }

  RenderSettings settings;
  image::AovSelection aovs;
  std::vector<world::Prototype> prototypes;
  // Per prototype, null where a constant albedo shades it; before the scenes, whose filters use them.
  std::vector<std::unique_ptr<PrototypeMaterials>> materials;
  EmbreeDevice device;  // declared before every Embree handle, so released after them
  std::vector<EmbreeScene> prototype_scenes;
  std::vector<bool> interpolate_normals;  // per prototype: needs_normal_interpolation()
  InstanceLayer instances;
  StillLayer still_layer;  // still instances' geometry, without an instance level
  SamplePattern samples;
  tbb::task_arena arena;
  FlushDenormalsObserver observer;

  void place_instances(const world::FrameDescription& frame, const std::vector<bool>& refitted, FrameContext& context);
};

namespace {}  // namespace

// The frame's scene: still instances in the still scene, the others in the instanced top level,
// which holds the still scene as its geometry 0 when there are both (still_layer.h).
void Renderer::Impl::place_instances(const world::FrameDescription& frame, const std::vector<bool>& refitted,
                                     FrameContext& context) {
  Impl& impl = *this;
  const bool motion_blur = impl.settings.shutter > 0.0;
  context.still_instances = StillLayer::select(frame.instances, impl.prototypes, motion_blur, impl.settings.bake_still);
  const std::size_t still = context.still_instances.size();
  impl.arena.execute([&] {
    flush_denormals_on_this_thread();
    RTCScene still_scene = nullptr;
    if (still != 0) {
      still_scene = impl.still_layer.update(frame.instances, context.still_instances, impl.prototypes,
                                            impl.prototype_scenes, impl.materials);
    }
    if (still == frame.instances.size() && still != 0) {
      context.scene = still_scene;
      context.levels = FrameContext::HitLevels::still_only;
      return;
    }
    std::vector<RTCScene> scenes;
    scenes.reserve(impl.prototype_scenes.size() + 1);
    for (const EmbreeScene& scene : impl.prototype_scenes) scenes.push_back(scene.get());
    if (still == 0) {
      impl.instances.update(frame.instances, scenes, refitted);
      context.scene = impl.instances.scene();
      return;
    }
    // Geometry 0: the still scene, numbered after the prototypes' scenes; then the moving instances.
    const auto still_index = static_cast<std::uint32_t>(scenes.size());
    scenes.push_back(still_scene);
    std::vector<bool> changed(scenes.size(), false);
    for (std::size_t p = 0; p < refitted.size(); ++p) changed[p] = refitted[p];
    changed[still_index] = impl.still_layer.changed();
    std::vector<world::Instance> top;
    top.reserve(frame.instances.size() - still + 1);
    world::Instance still_placement;
    still_placement.prototype = still_index;
    top.push_back(still_placement);
    context.top_instances.assign(1, 0);
    std::size_t next_still = 0;
    for (std::uint32_t i = 0; i < frame.instances.size(); ++i) {
      if (next_still < still && context.still_instances[next_still] == i) {
        ++next_still;
        continue;
      }
      top.push_back(frame.instances[i]);
      context.top_instances.push_back(i);
    }
    impl.instances.update(top, scenes, changed);
    context.scene = impl.instances.scene();
    context.levels = FrameContext::HitLevels::mixed;
  });
}

namespace {

// Validation before anything is built, so bad input never reaches Embree.
std::vector<world::Prototype> validated(std::vector<world::Prototype> prototypes, const RenderSettings& settings) {
  validate_settings(settings);
  for (std::size_t i = 0; i < prototypes.size(); ++i) validate_prototype(prototypes[i], i);
  return prototypes;
}

}  // namespace

Renderer::Renderer(std::vector<world::Prototype> prototypes, RenderSettings settings, image::AovSelection aovs)
    : impl_(std::make_unique<Impl>(validated(std::move(prototypes), settings), settings, aovs)) {}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

const RenderSettings& Renderer::settings() const noexcept { return impl_->settings; }

image::Image Renderer::render(const world::FrameDescription& frame, FrameStats* stats, const FramePasses* next,
                              image::Image storage) {
  Impl& impl = *impl_;
  const RenderSettings& settings = impl.settings;
  const Clock::time_point setup_start = Clock::now();
  const world::Camera camera(frame.camera, settings.width, settings.height);
  validate_instances(frame.instances, impl.prototypes.size());
  validate_lights(frame.lights);
  if (!world::is_finite(frame.background)) throw std::invalid_argument("frame background colour must be finite");

  validate_deformed(frame.deformed, impl.prototypes);

  const FloatingPointModeGuard keep_callers_mode;
  const Clock::time_point deform_start = Clock::now();
  std::vector<bool> refitted;
  impl.arena.execute([&] {
    flush_denormals_on_this_thread();
    refitted = apply_deformed(frame.deformed, impl.prototypes, impl.prototype_scenes, impl.device);
  });
  const double deform_seconds = seconds_since(deform_start);
  const Clock::time_point instance_start = Clock::now();
  FrameContext context;
  impl.place_instances(frame, refitted, context);
  const double instance_seconds = seconds_since(instance_start);

  context.camera_rays = camera.ray_basis();
  context.perspective = frame.camera.projection == world::CameraPose::Projection::perspective;
  context.samples = &impl.samples;
  context.background = glm::vec3(frame.background);
  context.motion_blur = settings.shutter > 0.0;
  context.instances.reserve(frame.instances.size());
  // Flat colours (pace render --shading speed): each instance its colour, unlit — one white ambient
  // light, no materials, textures or emission — so a pixel it covers holds exactly that colour.
  const bool flat = !frame.flat_colors.empty();
  if (flat && frame.flat_colors.size() != frame.instances.size()) {
    throw std::invalid_argument("flat colours: expected one per instance");
  }
  for (std::size_t i = 0; i < frame.instances.size(); ++i) {
    const world::Instance& instance = frame.instances[i];
    const PrototypeMaterials* materials = flat ? nullptr : impl.materials[instance.prototype].get();
    context.instances.push_back(shading_of(instance, impl.prototypes[instance.prototype],
                                           impl.interpolate_normals[instance.prototype], materials,
                                           context.motion_blur));
    if (flat) context.instances.back().albedo = frame.flat_colors[i];
    context.emission = context.emission || (materials != nullptr && materials->emits());
  }
  // Baked still instances: their geometric normals come out of Embree in world space, their vertex
  // normals are world space already.
  for (std::size_t g = 0; g < context.still_instances.size(); ++g) {
    if (!impl.still_layer.is_baked(g)) continue;
    InstanceShading& shading = context.instances[context.still_instances[g]];
    shading.normal_matrix = glm::mat3(1.0f);
    if (const world::TriangleMesh* baked = impl.still_layer.baked_mesh(g)) shading.mesh = baked;
  }
  if (flat) {
    context.ambient = glm::vec3(1.0f);
  } else {
    add_lights(frame.lights, context);
  }

  // Every pixel is traced, so the storage's old pixels never show.
  const std::size_t floats =
      image::Image::channels * static_cast<std::size_t>(settings.width) * static_cast<std::size_t>(settings.height);
  image::Image image = storage.rgba.size() == floats ? std::move(storage)
                                                     : image::make_image_for_overwrite(settings.width, settings.height);
  image.width = settings.width;
  image.height = settings.height;
  image.background = context.background;
  AovContext aovs;
  if (impl.aovs.any()) {
    aovs = make_aov_context(impl.aovs, frame, next, impl.prototypes, settings.width, settings.height, settings.samples);
    add_aov_planes(aovs, image);
    context.aovs = &aovs;
  }
  const double setup_seconds = seconds_since(setup_start);
  const int tiles_x = (settings.width + tile_side - 1) / tile_side;
  const int tiles_y = (settings.height + tile_side - 1) / tile_side;
  std::atomic<std::uint64_t> primary_rays{0};
  std::atomic<std::uint64_t> shadow_rays{0};

  const Clock::time_point trace_start = Clock::now();
  impl.arena.execute([&] {
    flush_denormals_on_this_thread();  // the caller works on tiles too, whether or not observed
    tbb::parallel_for(
        tbb::blocked_range<int>(0, tiles_x * tiles_y, 1),
        [&](const tbb::blocked_range<int>& range) {
          for (int t = range.begin(); t != range.end(); ++t) {
            const int x0 = (t % tiles_x) * tile_side;
            const int y0 = (t / tiles_x) * tile_side;
            const TileRect tile{x0, y0, std::min(x0 + tile_side, settings.width),
                                std::min(y0 + tile_side, settings.height)};
            const RayCounts counts = trace_tile(context, tile, image);
            primary_rays.fetch_add(counts.primary, std::memory_order_relaxed);
            shadow_rays.fetch_add(counts.shadow, std::memory_order_relaxed);
          }
        },
        tbb::simple_partitioner());
  });
  const double trace_seconds = seconds_since(trace_start);

  if (stats != nullptr) {
    stats->primary_rays = primary_rays.load();
    stats->shadow_rays = shadow_rays.load();
    stats->rays = stats->primary_rays + stats->shadow_rays;
    stats->trace_seconds = trace_seconds;
    stats->setup_seconds = setup_seconds;
    stats->deform_seconds = deform_seconds;
    stats->instance_seconds = instance_seconds;
  }
  return image;
}

}  // namespace pace::trace
