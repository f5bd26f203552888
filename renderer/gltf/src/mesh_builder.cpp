#include "mesh_builder.h"

#include <algorithm>
#include <map>

#include <fmt/core.h>

namespace pace::gltf {
namespace {

// One primitive's vertices as read, before merging.
struct PrimitiveData {
  std::vector<double> positions, normals, texcoords, colors;          // 3, 3, 2 and 4 numbers per vertex
  std::vector<std::uint32_t> corners;                                 // three per triangle
  std::vector<std::vector<double>> target_positions, target_normals;  // per target: 3 per vertex or empty
  std::vector<std::uint32_t> joints;                                  // per vertex: 4 per set
  std::vector<double> weights;
  int joint_sets = 0;
  int material = -1;
  std::size_t vertex_count() const noexcept { return positions.size() / 3; }
};

const int* attribute(const std::map<std::string, int>& attributes, const std::string& name) {
  const auto found = attributes.find(name);
  return found == attributes.end() ? nullptr : &found->second;
}

// Corner indices of the primitive's triangles (glTF 2.0 spec 3.7.2.1 for strips and fans).
std::vector<std::uint32_t> triangle_corners(const std::vector<std::uint32_t>& order, int mode, const std::string& where,
                                            const LoadContext& context) {
  const std::size_t n = order.size();
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    if (n % 3 != 0) context.fail(where, fmt::format("{} vertices do not make whole triangles", n));
    return order;
  }
  std::vector<std::uint32_t> corners;
  for (std::size_t i = 0; i + 2 < n; ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      // Every other triangle reversed, so that all keep the first one's winding.
      corners.insert(corners.end(), {order[i], order[i + 1 + i % 2], order[i + 2 - i % 2]});
    } else {
      corners.insert(corners.end(), {order[i + 1], order[i + 2], order[0]});
    }
  }
  return corners;
}

// Reads named attributes of one primitive (or morph target), each with one element per vertex.
class AttributeReader {
 public:
  AttributeReader(const std::map<std::string, int>& attributes, std::string where, const AccessorReader& accessors,
                  const LoadContext& context, std::size_t vertices)
      : attributes_(&attributes),
        where_(std::move(where)),
        accessors_(&accessors),
        context_(&context),
        vertices_(vertices) {}

  // Empty when the attribute is absent.
  std::vector<double> numbers(const std::string& name, int type, std::initializer_list<ComponentFormat> formats) const {
    const int* accessor = attribute(*attributes_, name);
    if (accessor == nullptr) return {};
    check_count(*accessor, name);
    return accessors_->numbers(*accessor, where_ + name, type, formats);
  }

  std::vector<std::uint32_t> integers(const std::string& name, int type) const {
    const int* accessor = attribute(*attributes_, name);
    check_count(*accessor, name);
    return accessors_->unsigned_integers(*accessor, where_ + name, type);
  }

  // COLOR_0 as RGBA (an RGB accessor gets alpha 1).
  std::vector<double> colors() const {
    const int* accessor = attribute(*attributes_, "COLOR_0");
    if (accessor == nullptr) return {};
    const std::string at = where_ + "COLOR_0";
    const bool rgb = accessors_->type(*accessor, at) == TINYGLTF_TYPE_VEC3;
    std::vector<double> values =
        numbers("COLOR_0", rgb ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4, {float32, unorm8, unorm16});
    if (!rgb) return values;
    std::vector<double> rgba;
    for (std::size_t v = 0; v < vertices_; ++v)
      rgba.insert(rgba.end(), {values[3 * v], values[3 * v + 1], values[3 * v + 2], 1.0});
    return rgba;
  }

  bool has(const std::string& name) const { return attribute(*attributes_, name) != nullptr; }

 private:
  void check_count(int accessor, const std::string& name) const {
    const std::size_t count = accessors_->count(accessor, where_ + name);
    if (count != vertices_) {
      context_->fail(where_ + name,
                     fmt::format("accessor {} has {} elements but POSITION has {}", accessor, count, vertices_));
    }
  }

  const std::map<std::string, int>* attributes_;
  std::string where_;
  const AccessorReader* accessors_;
  const LoadContext* context_;
  std::size_t vertices_;
};

PrimitiveData read_primitive(const tinygltf::Primitive& primitive, const std::string& where,
                             const AccessorReader& accessors, const LoadContext& context) {
  PrimitiveData data;
  const int position = *attribute(primitive.attributes, "POSITION");
  const std::size_t vertices = accessors.count(position, where + "/attributes/POSITION");
  const AttributeReader read(primitive.attributes, where + "/attributes/", accessors, context, vertices);
  // KHR_mesh_quantization: positions and texture coordinates of any component type.
  data.positions = read.numbers("POSITION", TINYGLTF_TYPE_VEC3, {});
  data.normals = read.numbers("NORMAL", TINYGLTF_TYPE_VEC3, {float32, snorm8, snorm16});
  data.texcoords = read.numbers("TEXCOORD_0", TINYGLTF_TYPE_VEC2, {});
  data.colors = read.colors();
  for (int set = 0; read.has(fmt::format("JOINTS_{}", set)); ++set) {
    const std::string weights = fmt::format("WEIGHTS_{}", set);
    if (!read.has(weights)) context.fail(where + "/attributes", fmt::format("JOINTS_{} without {}", set, weights));
    const std::vector<std::uint32_t> joints = read.integers(fmt::format("JOINTS_{}", set), TINYGLTF_TYPE_VEC4);
    const std::vector<double> w = read.numbers(weights, TINYGLTF_TYPE_VEC4, {float32, unorm8, unorm16});
    // Interleave: vertex v's slots of every set so far, then this set's four.
    std::vector<std::uint32_t> all_joints;
    std::vector<double> all_weights;
    const auto before = static_cast<std::size_t>(4 * set);
    for (std::size_t v = 0; v < vertices; ++v) {
      all_joints.insert(all_joints.end(), data.joints.begin() + static_cast<std::ptrdiff_t>(v * before),
                        data.joints.begin() + static_cast<std::ptrdiff_t>((v + 1) * before));
      all_joints.insert(all_joints.end(), joints.begin() + static_cast<std::ptrdiff_t>(4 * v),
                        joints.begin() + static_cast<std::ptrdiff_t>(4 * v + 4));
      all_weights.insert(all_weights.end(), data.weights.begin() + static_cast<std::ptrdiff_t>(v * before),
                         data.weights.begin() + static_cast<std::ptrdiff_t>((v + 1) * before));
      all_weights.insert(all_weights.end(), w.begin() + static_cast<std::ptrdiff_t>(4 * v),
                         w.begin() + static_cast<std::ptrdiff_t>(4 * v + 4));
    }
    data.joints = std::move(all_joints);
    data.weights = std::move(all_weights);
    data.joint_sets = set + 1;
  }
  for (std::size_t t = 0; t < primitive.targets.size(); ++t) {
    const AttributeReader target(primitive.targets[t], fmt::format("{}/targets/{}/", where, t), accessors, context,
                                 vertices);
    std::vector<double> moved = target.numbers("POSITION", TINYGLTF_TYPE_VEC3, {});
    if (moved.empty()) moved.assign(3 * vertices, 0.0);
    data.target_positions.push_back(std::move(moved));
    data.target_normals.push_back(target.numbers("NORMAL", TINYGLTF_TYPE_VEC3, {float32, snorm8, snorm16}));
  }
  std::vector<std::uint32_t> order;
  if (primitive.indices >= 0) {
    order = accessors.unsigned_integers(primitive.indices, where + "/indices", TINYGLTF_TYPE_SCALAR);
    for (std::size_t i = 0; i < order.size(); ++i) {
      if (order[i] >= vertices) {
        context.fail(pointer("accessors", static_cast<std::size_t>(primitive.indices)),
                     fmt::format("index {} is {}, past the {} vertices of {}", i, order[i], vertices, where));
      }
    }
  } else {
    order.resize(vertices);
    for (std::size_t v = 0; v < vertices; ++v) order[v] = static_cast<std::uint32_t>(v);
  }
  const int mode = primitive.mode == -1 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
  data.corners = triangle_corners(order, mode, where, context);
  data.material = primitive.material;
  return data;
}

glm::vec3 vec3_at(const std::vector<double>& values, std::size_t v) {
  return {static_cast<float>(values[3 * v]), static_cast<float>(values[3 * v + 1]),
          static_cast<float>(values[3 * v + 2])};
}

// Normals are stored unit length; a zero one stays zero (the renderer then uses the geometric normal).
glm::vec3 unit_or_zero(glm::vec3 v) {
  const float length = glm::length(v);
  return length > 0.0f ? v / length : glm::vec3(0.0f);
}

}  // namespace

std::shared_ptr<const Mesh> build_mesh(const Document& document, std::size_t index, const AccessorReader& accessors,
                                       const MaterialTable& materials, const LoadContext& context) {
  const tinygltf::Mesh& source = document.model.meshes[index];
  const std::string where = pointer("meshes", index);
  std::vector<PrimitiveData> primitives;
  std::size_t skipped = 0;
  for (std::size_t p = 0; p < source.primitives.size(); ++p) {
    const tinygltf::Primitive& primitive = source.primitives[p];
    const std::string at = fmt::format("{}/primitives/{}", where, p);
    const int mode = primitive.mode == -1 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (mode < TINYGLTF_MODE_POINTS || mode > TINYGLTF_MODE_TRIANGLE_FAN) {
      context.fail(at + "/mode", fmt::format("unknown primitive mode {}", mode));
    }
    if (mode < TINYGLTF_MODE_TRIANGLES) {
      ++skipped;
      continue;
    }
    if (attribute(primitive.attributes, "POSITION") == nullptr) {
      context.warn(fmt::format("{} has no POSITION and is not drawn", at));
      continue;
    }
    primitives.push_back(read_primitive(primitive, at, accessors, context));
    const PrimitiveData& read = primitives.back();
    const PrimitiveData& first = primitives.front();
    if (read.target_positions.size() != first.target_positions.size()) {
      context.fail(at + "/targets", fmt::format("{} morph targets, but the mesh's first primitive has {}",
                                                read.target_positions.size(), first.target_positions.size()));
    }
    if ((read.joint_sets == 0) != (first.joint_sets == 0)) {
      context.fail(at + "/attributes", "some primitives of the mesh are skinned (JOINTS_0) and others are not");
    }
  }
  if (skipped > 0) context.warn("points and lines are not drawn (pace draws triangles)");
  std::size_t triangles = 0;
  for (const PrimitiveData& primitive : primitives) triangles += primitive.corners.size() / 3;
  if (triangles == 0) return nullptr;

  auto mesh = std::make_shared<Mesh>();
  mesh->name = source.name.empty() ? fmt::format("mesh {}", index) : source.name;
  world::Prototype& rest = mesh->rest;
  rest.kind = world::Prototype::Kind::mesh;
  rest.name = mesh->name;
  world::TriangleMesh& geometry = rest.mesh;
  const auto all = [&](auto has) { return std::all_of(primitives.begin(), primitives.end(), has); };
  const auto any = [&](auto has) { return std::any_of(primitives.begin(), primitives.end(), has); };
  const bool normals = all([](const PrimitiveData& p) { return !p.normals.empty(); });
  if (!normals && any([](const PrimitiveData& p) { return !p.normals.empty(); })) {
    context.warn(fmt::format("{}: some primitives have no NORMAL; the whole mesh is shaded flat", where));
  }
  const bool texcoords = any([](const PrimitiveData& p) { return !p.texcoords.empty(); });
  const bool colors = any([](const PrimitiveData& p) { return !p.colors.empty(); });
  const std::size_t target_count = primitives.front().target_positions.size();
  int sets = 0;
  for (const PrimitiveData& p : primitives) sets = std::max(sets, p.joint_sets);
  mesh->targets.resize(target_count);
  mesh->skin.influences = 4 * sets;

  std::map<int, std::uint32_t> local_material;  // glTF material -> index into rest.materials
  for (std::size_t p = 0; p < primitives.size(); ++p) {
    const PrimitiveData& primitive = primitives[p];
    const auto base = static_cast<std::uint32_t>(geometry.positions.size());
    const std::size_t vertices = primitive.vertex_count();
    for (std::size_t v = 0; v < vertices; ++v) {
      geometry.positions.push_back(vec3_at(primitive.positions, v));
      if (normals) geometry.normals.push_back(unit_or_zero(vec3_at(primitive.normals, v)));
      if (texcoords) {
        geometry.texcoords.push_back(primitive.texcoords.empty()
                                         ? glm::vec2(0.0f)
                                         : glm::vec2(primitive.texcoords[2 * v], primitive.texcoords[2 * v + 1]));
      }
      if (colors) {
        geometry.colors.push_back(primitive.colors.empty()
                                      ? glm::vec4(1.0f)
                                      : glm::vec4(primitive.colors[4 * v], primitive.colors[4 * v + 1],
                                                  primitive.colors[4 * v + 2], primitive.colors[4 * v + 3]));
      }
      for (std::size_t t = 0; t < target_count; ++t) {
        mesh->targets[t].positions.push_back(vec3_at(primitive.target_positions[t], v));
        if (normals) {
          mesh->targets[t].normals.push_back(
              primitive.target_normals[t].empty() ? glm::vec3(0.0f) : vec3_at(primitive.target_normals[t], v));
        }
      }
      // Joint slots, padded with zero weights to the mesh's widest set count; weights rescaled to
      // sum to 1 (as three.js does), as exporters write them to limited precision.
      double sum = 0;
      for (int k = 0; k < 4 * primitive.joint_sets; ++k) sum += primitive.weights[v * 4 * primitive.joint_sets + k];
      for (int k = 0; k < 4 * sets; ++k) {
        const bool present = k < 4 * primitive.joint_sets;
        const std::size_t at = v * static_cast<std::size_t>(4 * primitive.joint_sets) + static_cast<std::size_t>(k);
        mesh->skin.joints.push_back(present ? primitive.joints[at] : 0);
        mesh->skin.weights.push_back(present ? static_cast<float>(sum > 0 ? primitive.weights[at] / sum : 0.0) : 0.0f);
      }
    }
    for (const std::uint32_t corner : primitive.corners) geometry.indices.push_back(base + corner);
    const std::string used_at = fmt::format("{}/primitives/{}/material", where, p);
    auto [slot, is_new] =
        local_material.try_emplace(primitive.material, static_cast<std::uint32_t>(rest.materials.size()));
    if (is_new) rest.materials.push_back(materials.material(primitive.material, used_at));
    geometry.triangle_materials.insert(geometry.triangle_materials.end(), primitive.corners.size() / 3, slot->second);
  }
  if (!source.weights.empty() && source.weights.size() != target_count) {
    context.fail(where + "/weights",
                 fmt::format("{} weights for {} morph targets", source.weights.size(), target_count));
  }
  mesh->default_weights = source.weights.empty() ? std::vector<double>(target_count, 0.0) : source.weights;
  for (const double w : mesh->default_weights) {
    if (!std::isfinite(w)) context.fail(where + "/weights", "expected finite numbers");
  }
  return mesh;
}

}  // namespace pace::gltf
