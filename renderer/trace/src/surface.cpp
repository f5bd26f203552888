#include "surface.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "lane_math.h"
#include "vertex_interpolation.h"

namespace pace::trace {
namespace {

// Shadow rays start this far off the surface, relative to the hit's coordinate magnitude,
// so that single-precision hits do not shadow themselves.
constexpr float relative_shadow_offset = 2e-4f;

// Object-space normals to world space: the inverse transpose of the instance's linear part at
// the ray's time (Embree interpolates instance matrices linearly between time steps).
glm::mat3 normal_matrix_at(const InstanceShading& instance, float time) noexcept {
  if (!instance.moving) return instance.normal_matrix;
  const glm::mat3 linear = instance.linear_open * (1.0f - time) + instance.linear_close * time;
  const float determinant = glm::determinant(linear);
  if (!(std::abs(determinant) > 0.0f) || !std::isfinite(determinant)) return instance.normal_matrix;
  return glm::transpose(glm::inverse(linear));
}

// The object-space normal each lane shades with (the vertex normal, else Embree's geometric one);
// lanes without a hit get +z.
struct ObjectNormals {
  LaneFloats x, y, z;
};

// The object-space vertex normal interpolated at the hit in `lane`, into `normals`.
[[gnu::always_inline]] inline void interpolate_vertex_normal(const world::TriangleMesh& mesh,
                                                             const RayHitPacket& packet, int lane,
                                                             ObjectNormals& normals) noexcept {
  const glm::vec3 n =
      at_barycentric(mesh.normals, mesh.indices, packet.hit.primID[lane], packet.hit.u[lane], packet.hit.v[lane]);
  normals.x[lane] = n.x;
  normals.y[lane] = n.y;
  normals.z[lane] = n.z;
}

// One normal matrix for every lane (all hits on one still instance: the common case of a coherent
// packet) or one per lane.
struct SharedMatrix {
  float m[9];
  [[nodiscard]] float at(int k, int /*lane*/) const noexcept { return m[k]; }
};
struct LaneMatrices {
  LaneFloats m[9];
  [[nodiscard]] float at(int k, int lane) const noexcept { return m[k][lane]; }
};

void store(const glm::mat3& from, float* to, int stride) noexcept {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) to[(3 * c + r) * stride] = from[c][r];
}

// Position, normals and shadow offset for every lane at once (the compiler runs this loop in
// SIMD): both sides of each choice are computed and one is selected.
template <class Matrix, bool smooth>
void geometry_lanes(const RayHitPacket& __restrict packet, const Matrix& __restrict m,
                    const ObjectNormals& __restrict normal, SurfacePacket& __restrict surfaces) noexcept {
  const RayPacket& ray = packet.ray;
  const auto& hit = packet.hit;
  for (int i = 0; i < packet_size; ++i) {
    const LaneBits is_hit = surfaces.hit[i];
    // Directions are not normalised (ray generation skips it); only their orientation matters.
    const float dx = ray.dir_x[i], dy = ray.dir_y[i], dz = ray.dir_z[i];
    const float t = select_lane(is_hit, ray.tfar[i], 0.0f);
    const float px = ray.org_x[i] + t * dx, py = ray.org_y[i] + t * dy, pz = ray.org_z[i] + t * dz;
    surfaces.position_x[i] = px;
    surfaces.position_y[i] = py;
    surfaces.position_z[i] = pz;
    surfaces.time[i] = ray.time[i];

    // Geometric normal to world; a degenerate one falls back to facing the ray.
    const float ngx = select_lane(is_hit, hit.Ng_x[i], 0.0f);
    const float ngy = select_lane(is_hit, hit.Ng_y[i], 0.0f);
    const float ngz = select_lane(is_hit, hit.Ng_z[i], 1.0f);
    const float wx = m.at(0, i) * ngx + m.at(3, i) * ngy + m.at(6, i) * ngz;
    const float wy = m.at(1, i) * ngx + m.at(4, i) * ngy + m.at(7, i) * ngz;
    const float wz = m.at(2, i) * ngx + m.at(5, i) * ngy + m.at(8, i) * ngz;
    const float w_length = std::sqrt(wx * wx + wy * wy + wz * wz);
    const float d_length = std::sqrt(dx * dx + dy * dy + dz * dz);
    const LaneBits usable = lane_bits(w_length > 0.0f) & lane_bits(w_length < infinity);
    float gx = select_lane(usable, wx / w_length, -dx / d_length);
    float gy = select_lane(usable, wy / w_length, -dy / d_length);
    float gz = select_lane(usable, wz / w_length, -dz / d_length);
    // Two-sided: face the viewer.
    const float towards_ray = select_lane(lane_bits(gx * dx + gy * dy + gz * dz > 0.0f), -1.0f, 1.0f);
    gx *= towards_ray, gy *= towards_ray, gz *= towards_ray;

    surfaces.geometric_x[i] = gx;
    surfaces.geometric_y[i] = gy;
    surfaces.geometric_z[i] = gz;
    if constexpr (!smooth) {  // no vertex normals: shade with the geometric normal
      surfaces.shading_x[i] = gx;
      surfaces.shading_y[i] = gy;
      surfaces.shading_z[i] = gz;
    } else {
      // Shading normal: the interpolated vertex normal (or the geometric one), on the viewer's side.
      const float nx = normal.x[i], ny = normal.y[i], nz = normal.z[i];
      const float vx = m.at(0, i) * nx + m.at(3, i) * ny + m.at(6, i) * nz;
      const float vy = m.at(1, i) * nx + m.at(4, i) * ny + m.at(7, i) * nz;
      const float vz = m.at(2, i) * nx + m.at(5, i) * ny + m.at(8, i) * nz;
      const float v_length = std::sqrt(vx * vx + vy * vy + vz * vz);
      const LaneBits interpolated = lane_bits(v_length > 0.0f) & lane_bits(v_length < infinity);
      float sx = select_lane(interpolated, vx / v_length, gx);
      float sy = select_lane(interpolated, vy / v_length, gy);
      float sz = select_lane(interpolated, vz / v_length, gz);
      const float same_side = select_lane(lane_bits(sx * gx + sy * gy + sz * gz < 0.0f), -1.0f, 1.0f);
      sx *= same_side, sy *= same_side, sz *= same_side;
      surfaces.shading_x[i] = sx;
      surfaces.shading_y[i] = sy;
      surfaces.shading_z[i] = sz;
    }
    const float magnitude = std::max(std::max(std::abs(px), std::abs(py)), std::abs(pz));
    surfaces.offset[i] = relative_shadow_offset * (1.0f + magnitude);
  }
}

// Embree's geometric normals as the object normals of every lane (placeholders where no hit).
void geometric_normals(const RayHitPacket& __restrict packet, const LaneInts& __restrict hit,
                       ObjectNormals& __restrict normals) noexcept {
  for (int i = 0; i < packet_size; ++i) {
    normals.x[i] = select_lane(hit[i], packet.hit.Ng_x[i], 0.0f);
    normals.y[i] = select_lane(hit[i], packet.hit.Ng_y[i], 0.0f);
    normals.z[i] = select_lane(hit[i], packet.hit.Ng_z[i], 1.0f);
  }
}

// Each lane's material from its own instance (surface_material()).
void read_materials(const FrameContext& frame, const RayHitPacket& __restrict packet, LaneMask hits,
                    SurfacePacket& __restrict surfaces) noexcept {
  for (int lane = 0; lane < packet_size; ++lane) {
    const bool is_hit = (hits >> lane) & 1u;
    const MaterialSample material =
        is_hit ? surface_material(frame, packet, lane) : MaterialSample{glm::vec3(0.0f), glm::vec3(0.0f)};
    surfaces.hit[lane] = lane_bits(is_hit);
    surfaces.albedo_r[lane] = material.albedo.r;
    surfaces.albedo_g[lane] = material.albedo.g;
    surfaces.albedo_b[lane] = material.albedo.b;
    if (frame.emission) {
      surfaces.emissive_r[lane] = material.emissive.r;
      surfaces.emissive_g[lane] = material.emissive.g;
      surfaces.emissive_b[lane] = material.emissive.b;
    }
  }
}

// The instance every hit lane belongs to when it is one (hits != 0), else null.
const InstanceShading* shared_instance(const FrameContext& frame, const RayHitPacket& packet, LaneMask hits) noexcept {
  const unsigned id = packet.hit.instID[0][std::countr_zero(hits)];
  LaneBits differs = 0;  // branch-free over all lanes
  for (int i = 0; i < packet_size; ++i)
    differs |= lane_bits(packet.hit.instID[0][i] != id) & lane_bits((hits >> i) & 1u);
  return differs == 0 ? &frame.instances[id] : nullptr;
}

// Every hit lane on one instance shaded by a constant albedo (the common case of a coherent
// packet): what surface_material() gives each lane, without a lookup per lane.
void constant_materials(const InstanceShading& instance, bool emission, SurfacePacket& __restrict surfaces) noexcept {
  const glm::vec3 albedo = instance.albedo;
  for (int lane = 0; lane < packet_size; ++lane) {
    const LaneBits hit = surfaces.hit[lane];
    surfaces.albedo_r[lane] = select_lane(hit, albedo.r, 0.0f);
    surfaces.albedo_g[lane] = select_lane(hit, albedo.g, 0.0f);
    surfaces.albedo_b[lane] = select_lane(hit, albedo.b, 0.0f);
  }
  if (emission) {
    for (int lane = 0; lane < packet_size; ++lane)
      surfaces.emissive_r[lane] = surfaces.emissive_g[lane] = surfaces.emissive_b[lane] = 0.0f;
  }
}

}  // namespace

void read_surfaces(const FrameContext& frame, const RayHitPacket& __restrict packet, LaneMask hits,
                   SurfaceDetail detail, SurfacePacket& __restrict surfaces) noexcept {
  surfaces.hits = hits;
  const InstanceShading* shared = hits != 0 ? shared_instance(frame, packet, hits) : nullptr;
  if (shared != nullptr && shared->materials == nullptr) {
    for (int lane = 0; lane < packet_size; ++lane) surfaces.hit[lane] = lane_bits((hits >> lane) & 1u);
    constant_materials(*shared, frame.emission, surfaces);
  } else {
    read_materials(frame, packet, hits, surfaces);
  }
  if (detail == SurfaceDetail::material || hits == 0) return;

  ObjectNormals normals;
  geometric_normals(packet, surfaces.hit, normals);
  if (shared != nullptr && !shared->moving) {  // one normal matrix for every lane
    SharedMatrix matrix;
    store(shared->normal_matrix, matrix.m, 1);
    if (!shared->interpolate_normals) {
      geometry_lanes<SharedMatrix, false>(packet, matrix, normals, surfaces);
      return;
    }
    for (LaneMask left = hits; left != 0; left &= left - 1)
      interpolate_vertex_normal(*shared->mesh, packet, std::countr_zero(left), normals);
    geometry_lanes<SharedMatrix, true>(packet, matrix, normals, surfaces);
    return;
  }
  LaneMatrices matrices;
  for (int lane = 0; lane < packet_size; ++lane) {
    if (!((hits >> lane) & 1u)) {
      store(glm::mat3(1.0f), &matrices.m[0][lane], packet_size);
      continue;
    }
    const InstanceShading& instance = frame.instances[packet.hit.instID[0][lane]];
    store(normal_matrix_at(instance, packet.ray.time[lane]), &matrices.m[0][lane], packet_size);
    if (instance.interpolate_normals) interpolate_vertex_normal(*instance.mesh, packet, lane, normals);
  }
  geometry_lanes<LaneMatrices, true>(packet, matrices, normals, surfaces);
}

}  // namespace pace::trace
