#include "shading.h"

#include <algorithm>
#include <cmath>

#include "lane_math.h"

namespace pace::trace {
namespace {

// How a light reaches a surface: from a direction; from a point by the inverse square law; from a
// point with KHR_lights_punctual's range window and spot cone (its "Range Property" and "Spot"
// sections) on top, which plain point lights do not pay for.
enum class LightShape { directional, point, shaped_point };

// Lambert terms of `light` for every lane, and the shadow rays that test them: every lane of
// `shadow` is written (lanes not lit get an empty segment). Returns how many lanes are lit.
template <LightShape shape>
int light_lanes(const ShadowLight& light, const SurfacePacket& __restrict s, RayPacket& __restrict shadow,
                ValidLanes& __restrict valid, PacketRadiance& __restrict add) noexcept {
  constexpr bool point_light = shape != LightShape::directional;
  const float lx = light.position.x, ly = light.position.y, lz = light.position.z;
  const float radiance_r = light.radiance.r, radiance_g = light.radiance.g, radiance_b = light.radiance.b;
  // Range window max(0, 1 − (d / range)⁴), 1 without a range; spot factor clamp(cos · scale +
  // offset, 0, 1)², 1 for a point light (scale 0, offset 1).
  const float inverse_range_squared = light.inverse_range * light.inverse_range;
  const float cone_scale = light.is_spot ? light.cone_scale : 0.0f;
  const float cone_offset = light.is_spot ? light.cone_offset : 1.0f;
  const float sdx = light.spot_direction.x, sdy = light.spot_direction.y, sdz = light.spot_direction.z;
  int traced = 0;
  for (int i = 0; i < packet_size; ++i) {
    const float px = s.position_x[i], py = s.position_y[i], pz = s.position_z[i];
    const float gx = s.geometric_x[i], gy = s.geometric_y[i], gz = s.geometric_z[i];
    const float offset = s.offset[i];
    float tx = light.towards_light.x, ty = light.towards_light.y, tz = light.towards_light.z;
    float distance = infinity, squared = infinity, falloff = 1.0f;
    LaneBits reachable = -1;
    if constexpr (point_light) {
      const float ox = lx - px, oy = ly - py, oz = lz - pz;
      squared = ox * ox + oy * oy + oz * oz;
      reachable = lane_bits(squared > 0.0f) & lane_bits(squared < infinity);
      distance = std::sqrt(squared);
      tx = ox / distance, ty = oy / distance, tz = oz / distance;
      falloff = 1.0f / squared;
    }
    if constexpr (shape == LightShape::shaped_point) {
      const float ratio_squared = squared * inverse_range_squared;  // (d / range)²
      const float window = std::max(0.0f, 1.0f - ratio_squared * ratio_squared);
      const float along = -(sdx * tx + sdy * ty + sdz * tz);  // cosine between the spot axis and the light ray
      const float cone = std::min(1.0f, std::max(0.0f, along * cone_scale + cone_offset));
      falloff *= window * (cone * cone);
      reachable &= lane_bits(falloff > 0.0f);  // outside the cone or beyond the range: no shadow ray
    }
    const float cosine = s.shading_x[i] * tx + s.shading_y[i] * ty + s.shading_z[i] * tz;
    // Lights below the geometric surface are blocked by the surface itself.
    const float facing = gx * tx + gy * ty + gz * tz;
    const LaneBits lit = s.hit[i] & reachable & lane_bits(cosine > 0.0f) & lane_bits(facing > 0.0f);
    const float segment = point_light ? std::max(0.0f, distance - offset) : infinity;
    shadow.org_x[i] = select_lane(lit, px + offset * gx, 0.0f);
    shadow.org_y[i] = select_lane(lit, py + offset * gy, 0.0f);
    shadow.org_z[i] = select_lane(lit, pz + offset * gz, 0.0f);
    shadow.dir_x[i] = select_lane(lit, tx, 0.0f);
    shadow.dir_y[i] = select_lane(lit, ty, 0.0f);
    shadow.dir_z[i] = select_lane(lit, tz, 1.0f);
    shadow.tfar[i] = select_lane(lit, segment, -infinity);
    shadow.time[i] = select_lane(lit, s.time[i], 0.0f);
    shadow.mask[i] = static_cast<unsigned>(lit);
    valid.lane[i] = lit;  // Embree's -1 / 0
    const float weight = cosine * falloff;
    add.r[i] = s.albedo_r[i] * radiance_r * weight;
    add.g[i] = s.albedo_g[i] * radiance_g * weight;
    add.b[i] = s.albedo_b[i] * radiance_b * weight;
    traced -= lit;
  }
  return traced;
}

// One shadow packet for `light`: adds its Lambert term to every hit lane that faces it and sees
// it. Returns the shadow rays traced.
std::uint64_t add_light(const FrameContext& frame, const ShadowLight& light, const SurfacePacket& s, RayPacket& shadow,
                        PacketRadiance& radiance) noexcept {
  PacketRadiance add;
  ValidLanes valid(0);
  const int traced = !light.is_point ? light_lanes<LightShape::directional>(light, s, shadow, valid, add)
                     : (light.is_spot || light.inverse_range > 0.0f)
                         ? light_lanes<LightShape::shaped_point>(light, s, shadow, valid, add)
                         : light_lanes<LightShape::point>(light, s, shadow, valid, add);
  if (traced == 0) return 0;
  check_packet(shadow, "shadow");
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  occluded(valid, frame.scene, context, shadow);
  for (int i = 0; i < packet_size; ++i) {
    // Embree marks an occluded ray by setting tfar to -inf; lanes not traced keep -inf.
    const LaneBits visible = lane_bits(shadow.tfar[i] >= 0.0f);
    radiance.r[i] += select_lane(visible, add.r[i], 0.0f);
    radiance.g[i] += select_lane(visible, add.g[i], 0.0f);
    radiance.b[i] += select_lane(visible, add.b[i], 0.0f);
  }
  return static_cast<std::uint64_t>(traced);
}

}  // namespace

void prepare_shadow_packet(RayPacket& shadow) noexcept {
  poison_packet(shadow);
  for (int lane = 0; lane < packet_size; ++lane) disable_lane(shadow, lane);
}

std::uint64_t shade_packet(const FrameContext& frame, const SurfacePacket& s, RayPacket& shadow,
                           PacketRadiance& radiance) noexcept {
  const glm::vec3 ambient = frame.ambient, background = frame.background;
  for (int i = 0; i < packet_size; ++i) {
    radiance.r[i] = select_lane(s.hit[i], s.albedo_r[i] * ambient.r, background.r);
    radiance.g[i] = select_lane(s.hit[i], s.albedo_g[i] * ambient.g, background.g);
    radiance.b[i] = select_lane(s.hit[i], s.albedo_b[i] * ambient.b, background.b);
  }
  if (frame.emission) {  // emitted light adds to what is reflected; missed lanes hold 0
    for (int i = 0; i < packet_size; ++i) {
      radiance.r[i] += s.emissive_r[i];
      radiance.g[i] += s.emissive_g[i];
      radiance.b[i] += s.emissive_b[i];
    }
  }
  if (s.hits == 0) return 0;
  std::uint64_t shadow_rays = 0;
  for (const ShadowLight& light : frame.shadow_lights) shadow_rays += add_light(frame, light, s, shadow, radiance);
  return shadow_rays;
}

}  // namespace pace::trace
