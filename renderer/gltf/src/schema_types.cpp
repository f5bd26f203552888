#include "schema_types.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <string>

#include <fmt/format.h>

#include "json_checks.h"

namespace pace::gltf {
namespace {

using json = nlohmann::json;

enum class Kind {
  object,   // an object with `fields`
  objects,  // an array of objects with `fields`
  string,
  number,
  boolean,
  whole,       // a number (a count, an offset, an enum: its range is checked where it is read)
  index,       // an index into another array: a whole number ≥ 0
  numbers,     // an array of numbers
  indices,     // an array of indices
  strings,     // an array of strings
  index_map,   // an object whose values are indices (a primitive's attributes)
  index_maps,  // an array of them (morph targets)
};

struct Field;
struct Fields {
  const Field* first = nullptr;
  std::size_t count = 0;
};

// One property of a glTF object. `read`: pace reads it (a wrong type is refused); otherwise a wrong
// type is a warning. A property inside one pace does not read is not read either.
struct Field {
  const char* key;
  Kind kind;
  bool read;
  Fields fields = {};  // object, objects: the properties of the object(s)
};

template <std::size_t N>
constexpr Fields fields_of(const Field (&array)[N]) {
  return {array, N};
}

constexpr bool read = true;
constexpr bool unread = false;

// The glTF 2.0 schema (and the extensions pace reads), property by property. Every object may also
// have `extensions` (an object; unless listed, pace reads none of it) and `extras` (anything).
// `read` inside an object says whether pace reads the property when it reads the object: nothing
// in a normal texture is read, since the normal texture is not.
constexpr Field texture_transform[] = {{"offset", Kind::numbers, read},
                                       {"rotation", Kind::number, read},
                                       {"scale", Kind::numbers, read},
                                       {"texCoord", Kind::index, read}};
constexpr Field texture_info_extensions[] = {
    {texture_transform_extension, Kind::object, read, fields_of(texture_transform)}};
constexpr Field texture_info[] = {{"index", Kind::index, read},
                                  {"texCoord", Kind::index, read},
                                  {"extensions", Kind::object, read, fields_of(texture_info_extensions)}};
constexpr Field normal_texture_info[] = {{"index", Kind::index, read},
                                         {"texCoord", Kind::index, read},
                                         {"scale", Kind::number, read},
                                         {"extensions", Kind::object, read, fields_of(texture_info_extensions)}};
constexpr Field occlusion_texture_info[] = {{"index", Kind::index, read},
                                            {"texCoord", Kind::index, read},
                                            {"strength", Kind::number, read},
                                            {"extensions", Kind::object, read, fields_of(texture_info_extensions)}};
constexpr Field metallic_roughness[] = {{"baseColorFactor", Kind::numbers, read},
                                        {"baseColorTexture", Kind::object, read, fields_of(texture_info)},
                                        {"metallicFactor", Kind::number, unread},
                                        {"roughnessFactor", Kind::number, unread},
                                        {"metallicRoughnessTexture", Kind::object, unread, fields_of(texture_info)}};
constexpr Field emissive_strength[] = {{"emissiveStrength", Kind::number, read}};
constexpr Field material_extensions[] = {
    {"KHR_materials_emissive_strength", Kind::object, read, fields_of(emissive_strength)}};
constexpr Field material[] = {{"name", Kind::string, read},
                              {"pbrMetallicRoughness", Kind::object, read, fields_of(metallic_roughness)},
                              {"normalTexture", Kind::object, unread, fields_of(normal_texture_info)},
                              {"occlusionTexture", Kind::object, unread, fields_of(occlusion_texture_info)},
                              {"emissiveTexture", Kind::object, read, fields_of(texture_info)},
                              {"emissiveFactor", Kind::numbers, read},
                              {"alphaMode", Kind::string, read},
                              {"alphaCutoff", Kind::number, read},
                              {"doubleSided", Kind::boolean, read},
                              {"extensions", Kind::object, read, fields_of(material_extensions)}};

constexpr Field sparse_indices[] = {
    {"bufferView", Kind::index, read}, {"byteOffset", Kind::whole, read}, {"componentType", Kind::whole, read}};
constexpr Field sparse_values[] = {{"bufferView", Kind::index, read}, {"byteOffset", Kind::whole, read}};
constexpr Field sparse[] = {{"count", Kind::whole, read},
                            {"indices", Kind::object, read, fields_of(sparse_indices)},
                            {"values", Kind::object, read, fields_of(sparse_values)}};
constexpr Field accessor[] = {{"bufferView", Kind::index, read},
                              {"byteOffset", Kind::whole, read},
                              {"componentType", Kind::whole, read},
                              {"normalized", Kind::boolean, read},
                              {"count", Kind::whole, read},
                              {"type", Kind::string, read},
                              {"max", Kind::numbers, read},
                              {"min", Kind::numbers, read},
                              {"sparse", Kind::object, read, fields_of(sparse)},
                              {"name", Kind::string, unread}};

constexpr Field channel_target[] = {{"node", Kind::index, read}, {"path", Kind::string, read}};
constexpr Field channel[] = {{"sampler", Kind::index, read}, {"target", Kind::object, read, fields_of(channel_target)}};
constexpr Field animation_sampler[] = {
    {"input", Kind::index, read}, {"interpolation", Kind::string, read}, {"output", Kind::index, read}};
constexpr Field animation[] = {{"channels", Kind::objects, read, fields_of(channel)},
                               {"samplers", Kind::objects, read, fields_of(animation_sampler)},
                               {"name", Kind::string, read}};

constexpr Field asset[] = {{"copyright", Kind::string, unread},
                           {"generator", Kind::string, unread},
                           {"version", Kind::string, read},
                           {"minVersion", Kind::string, unread}};
constexpr Field buffer[] = {
    {"uri", Kind::string, read}, {"byteLength", Kind::whole, read}, {"name", Kind::string, unread}};
constexpr Field buffer_view[] = {{"buffer", Kind::index, read},     {"byteOffset", Kind::whole, read},
                                 {"byteLength", Kind::whole, read}, {"byteStride", Kind::whole, read},
                                 {"target", Kind::whole, unread},   {"name", Kind::string, unread}};
constexpr Field orthographic[] = {{"xmag", Kind::number, read},
                                  {"ymag", Kind::number, read},
                                  {"zfar", Kind::number, unread},
                                  {"znear", Kind::number, read}};
constexpr Field perspective[] = {{"aspectRatio", Kind::number, read},
                                 {"yfov", Kind::number, read},
                                 {"zfar", Kind::number, unread},
                                 {"znear", Kind::number, read}};
constexpr Field camera[] = {{"orthographic", Kind::object, read, fields_of(orthographic)},
                            {"perspective", Kind::object, read, fields_of(perspective)},
                            {"type", Kind::string, read},
                            {"name", Kind::string, read}};
constexpr Field image[] = {{"uri", Kind::string, read},
                           {"mimeType", Kind::string, unread},
                           {"bufferView", Kind::index, read},
                           {"name", Kind::string, read}};
constexpr Field primitive[] = {{"attributes", Kind::index_map, read},
                               {"indices", Kind::index, read},
                               {"material", Kind::index, read},
                               {"mode", Kind::whole, read},
                               {"targets", Kind::index_maps, read}};
constexpr Field mesh[] = {{"primitives", Kind::objects, read, fields_of(primitive)},
                          {"weights", Kind::numbers, read},
                          {"name", Kind::string, read}};
constexpr Field node_light_fields[] = {{"light", Kind::index, read}};
constexpr Field node_extensions[] = {{"KHR_lights_punctual", Kind::object, read, fields_of(node_light_fields)}};
constexpr Field node[] = {{"camera", Kind::index, read},
                          {"children", Kind::indices, read},
                          {"skin", Kind::index, read},
                          {"matrix", Kind::numbers, read},
                          {"mesh", Kind::index, read},
                          {"rotation", Kind::numbers, read},
                          {"scale", Kind::numbers, read},
                          {"translation", Kind::numbers, read},
                          {"weights", Kind::numbers, read},
                          {"name", Kind::string, read},
                          {"extensions", Kind::object, read, fields_of(node_extensions)}};
constexpr Field sampler[] = {{"magFilter", Kind::whole, read},
                             {"minFilter", Kind::whole, unread},
                             {"wrapS", Kind::whole, read},
                             {"wrapT", Kind::whole, read},
                             {"name", Kind::string, unread}};
constexpr Field scene[] = {{"nodes", Kind::indices, read}, {"name", Kind::string, unread}};
constexpr Field skin[] = {{"inverseBindMatrices", Kind::index, read},
                          {"skeleton", Kind::index, unread},
                          {"joints", Kind::indices, read},
                          {"name", Kind::string, read}};
constexpr Field texture[] = {
    {"sampler", Kind::index, read}, {"source", Kind::index, read}, {"name", Kind::string, unread}};
constexpr Field spot[] = {{"innerConeAngle", Kind::number, read}, {"outerConeAngle", Kind::number, read}};
constexpr Field light[] = {{"color", Kind::numbers, read},
                           {"intensity", Kind::number, read},
                           {"type", Kind::string, read},
                           {"range", Kind::number, read},
                           {"spot", Kind::object, read, fields_of(spot)},
                           {"name", Kind::string, read}};
constexpr Field lights[] = {{"lights", Kind::objects, read, fields_of(light)}};
constexpr Field root_extensions[] = {{"KHR_lights_punctual", Kind::object, read, fields_of(lights)}};
constexpr Field gltf_root[] = {{"extensionsUsed", Kind::strings, read},
                               {"extensionsRequired", Kind::strings, read},
                               {"accessors", Kind::objects, read, fields_of(accessor)},
                               {"animations", Kind::objects, read, fields_of(animation)},
                               {"asset", Kind::object, read, fields_of(asset)},
                               {"buffers", Kind::objects, read, fields_of(buffer)},
                               {"bufferViews", Kind::objects, read, fields_of(buffer_view)},
                               {"cameras", Kind::objects, read, fields_of(camera)},
                               {"images", Kind::objects, read, fields_of(image)},
                               {"materials", Kind::objects, read, fields_of(material)},
                               {"meshes", Kind::objects, read, fields_of(mesh)},
                               {"nodes", Kind::objects, read, fields_of(node)},
                               {"samplers", Kind::objects, read, fields_of(sampler)},
                               {"scene", Kind::index, read},
                               {"scenes", Kind::objects, read, fields_of(scene)},
                               {"skins", Kind::objects, read, fields_of(skin)},
                               {"textures", Kind::objects, read, fields_of(texture)},
                               {"extensions", Kind::object, read, fields_of(root_extensions)}};

// A key as a JSON pointer spells it (RFC 6901: '~' as "~0", '/' as "~1").
std::string escaped(const std::string& key) {
  std::string result;
  for (const char c : key) result += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return result;
}

bool is_index(const json& value) {
  if (value.is_number_unsigned()) return true;
  if (value.is_number_integer()) return value.get<std::int64_t>() >= 0;
  return value.is_number_float() && value.get<double>() >= 0 && std::floor(value.get<double>()) == value.get<double>();
}

class TypeChecker {
 public:
  explicit TypeChecker(const LoadContext& context) : context_(context) {}

  void check_object(const json& object, const std::string& where, Fields fields, bool read) const {
    for (std::size_t i = 0; i < fields.count; ++i) {
      const Field& field = fields.first[i];
      const auto found = object.find(field.key);
      if (found != object.end()) check(*found, where + "/" + escaped(field.key), field, read && field.read);
    }
    const auto found = object.find("extensions");
    const bool listed = std::any_of(fields.first, fields.first + fields.count,
                                    [](const Field& field) { return std::string(field.key) == "extensions"; });
    if (found != object.end() && !listed && !found->is_object()) {
      problem(where + "/extensions", "expected an object, got " + describe(*found), false);
    }
  }

 private:
  // A wrong type: refused where pace reads it, else one warning.
  void problem(const std::string& where, const std::string& what, bool read) const {
    if (read) context_.fail(where, what);
    context_.warn(fmt::format("{}: {}; pace does not read it, so it is ignored", where, what));
  }

  void expect(bool ok, const json& value, const std::string& where, const char* expected, bool read) const {
    if (!ok) problem(where, fmt::format("expected {}, got {}", expected, describe(value)), read);
  }

  // Each element of an array: `ok` or a problem at its own pointer.
  template <class Ok>
  void each(const json& value, const std::string& where, const char* expected, bool read, Ok&& ok) const {
    if (!value.is_array()) return problem(where, "expected an array, got " + describe(value), read);
    for (std::size_t i = 0; i < value.size(); ++i)
      expect(ok(value[i]), value[i], fmt::format("{}/{}", where, i), expected, read);
  }

  void check_index_map(const json& value, const std::string& where, bool read) const {
    if (!value.is_object()) return problem(where, "expected an object, got " + describe(value), read);
    for (const auto& [key, index] : value.items())
      expect(is_index(index), index, where + "/" + escaped(key), "an index (a whole number ≥ 0)", read);
  }

  void check(const json& value, const std::string& where, const Field& field, bool read) const {
    switch (field.kind) {
      case Kind::object:
        if (!value.is_object()) return problem(where, "expected an object, got " + describe(value), read);
        return check_object(value, where, field.fields, read);
      case Kind::objects:
        if (!value.is_array()) return problem(where, "expected an array, got " + describe(value), read);
        for (std::size_t i = 0; i < value.size(); ++i) {
          const std::string at = fmt::format("{}/{}", where, i);
          if (!value[i].is_object()) {
            problem(at, "expected an object, got " + describe(value[i]), read);
            continue;
          }
          check_object(value[i], at, field.fields, read);
        }
        return;
      case Kind::string: return expect(value.is_string(), value, where, "a string", read);
      case Kind::number: return expect(value.is_number(), value, where, "a number", read);
      case Kind::boolean: return expect(value.is_boolean(), value, where, "true or false", read);
      case Kind::whole: return expect(value.is_number(), value, where, "a whole number", read);
      case Kind::index: return expect(is_index(value), value, where, "an index (a whole number ≥ 0)", read);
      case Kind::numbers:
        return each(value, where, "a number", read, [](const json& element) { return element.is_number(); });
      case Kind::indices: return each(value, where, "an index (a whole number ≥ 0)", read, is_index);
      case Kind::strings:
        return each(value, where, "a string", read, [](const json& element) { return element.is_string(); });
      case Kind::index_map: return check_index_map(value, where, read);
      case Kind::index_maps:
        if (!value.is_array()) return problem(where, "expected an array, got " + describe(value), read);
        for (std::size_t i = 0; i < value.size(); ++i) check_index_map(value[i], fmt::format("{}/{}", where, i), read);
        return;
    }
  }

  const LoadContext& context_;
};

}  // namespace

void check_schema_types(const json& root, const LoadContext& context) {
  TypeChecker(context).check_object(root, "", fields_of(gltf_root), true);
  const auto used = root.find("extensionsUsed");
  if (used == root.end()) return;
  for (std::size_t i = 0; i < used->size(); ++i) {
    const std::string name = (*used)[i].get<std::string>();
    if (std::find(std::begin(supported_extensions), std::end(supported_extensions), name) ==
        std::end(supported_extensions)) {
      context.warn(fmt::format("{}: extension \"{}\" is not read by pace; the file is drawn without it",
                               pointer("extensionsUsed", i), name));
    }
  }
}

}  // namespace pace::gltf
