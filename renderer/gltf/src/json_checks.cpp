#include "json_checks.h"

#include <algorithm>
#include <cctype>
#include <string_view>
#include <utility>
#include <variant>

#include <fmt/format.h>
#include <tiny_gltf.h>

#include "pace/base/json_text.h"
#include "schema_types.h"

namespace pace::gltf {
namespace fs = std::filesystem;
namespace {

using json = nlohmann::json;

// Larger than any byte count a buffer can hold (JSON whole numbers are exact up to 2^53).
constexpr std::uint64_t max_byte_count = std::uint64_t{1} << 53;

const json* member(const json& object, const char* key) {
  if (!object.is_object()) return nullptr;
  const auto found = object.find(key);
  return found == object.end() ? nullptr : &*found;
}

// The elements of an optional top-level array (empty when absent); an error when it is not an array
// of objects.
std::vector<const json*> objects_of(const json& root, const char* key, const LoadContext& context) {
  std::vector<const json*> result;
  const json* array = member(root, key);
  if (array == nullptr) return result;
  if (!array->is_array()) context.fail(std::string("/") + key, "expected an array, got " + describe(*array));
  for (std::size_t i = 0; i < array->size(); ++i) {
    if (!(*array)[i].is_object()) context.fail(pointer(key, i), "expected an object, got " + describe((*array)[i]));
    result.push_back(&(*array)[i]);
  }
  return result;
}

std::uint64_t whole_number(const json& value, const std::string& where, std::uint64_t low, std::uint64_t high,
                           const LoadContext& context) {
  // A float converts only below 2^64 (larger ones are undefined behaviour to cast); such a value is
  // out of every range here anyway.
  const bool whole = value.is_number_unsigned() || (value.is_number_integer() && value.get<std::int64_t>() >= 0) ||
                     (value.is_number_float() && value.get<double>() >= 0 && value.get<double>() < 0x1p64 &&
                      value.get<double>() == static_cast<double>(static_cast<std::uint64_t>(value.get<double>())));
  const std::uint64_t number = !whole                    ? 0
                               : value.is_number_float() ? static_cast<std::uint64_t>(value.get<double>())
                                                         : value.get<std::uint64_t>();
  if (!whole || number < low || number > high) {
    context.fail(where, fmt::format("expected a whole number from {} to {}, got {}", low, high, describe(value)));
  }
  return number;
}

std::uint64_t optional_whole_number(const json& object, const char* key, const std::string& where,
                                    std::uint64_t fallback, std::uint64_t low, std::uint64_t high,
                                    const LoadContext& context) {
  const json* value = member(object, key);
  return value == nullptr ? fallback : whole_number(*value, where + "/" + key, low, high, context);
}

const std::string* optional_string(const json& object, const char* key, const std::string& where,
                                   const LoadContext& context) {
  const json* value = member(object, key);
  if (value == nullptr) return nullptr;
  if (!value->is_string()) context.fail(where + "/" + key, "expected a string, got " + describe(*value));
  return value->get_ptr<const std::string*>();
}

// RFC 3986 percent-decoding (a '+' stays a '+').
std::string percent_decoded(const std::string& uri, const std::string& where, const LoadContext& context) {
  std::string result;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] != '%') {
      result += uri[i];
      continue;
    }
    if (i + 2 >= uri.size() || !std::isxdigit(static_cast<unsigned char>(uri[i + 1])) ||
        !std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      context.fail(where, fmt::format("\"{}\": a '%' must be followed by two hexadecimal digits", uri));
    }
    result += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
    i += 2;
  }
  return result;
}

// "scheme:" before any '/' (RFC 3986 3.1); a Windows drive letter is one letter, not a scheme.
bool has_scheme(const std::string& uri) {
  const std::size_t colon = uri.find(':');
  if (colon == std::string::npos || colon < 2 || uri.find('/') < colon) return false;
  return std::isalpha(static_cast<unsigned char>(uri[0])) &&
         std::all_of(uri.begin(), uri.begin() + static_cast<std::ptrdiff_t>(colon), [](char c) {
           return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.';
         });
}

// The bytes a base64 payload decodes to; an error unless it is well-formed base64.
std::uint64_t base64_bytes(std::string_view payload, const std::string& where, const LoadContext& context) {
  std::size_t length = payload.size();
  std::size_t padding = 0;
  while (length > 0 && payload[length - 1] == '=' && padding < 2) --length, ++padding;
  const bool alphabet = std::all_of(payload.begin(), payload.begin() + static_cast<std::ptrdiff_t>(length), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/';
  });
  if (!alphabet || (length + padding) % 4 != 0 || length % 4 == 1) {
    context.fail(where, "the data: URI is not well-formed base64");
  }
  return length / 4 * 3 + (length % 4 == 0 ? 0 : length % 4 - 1);
}

// A data: URI tinygltf decodes (it knows these media types, base64 only); the bytes it holds.
std::uint64_t data_uri_bytes(const std::string& uri, const std::string& where, const LoadContext& context) {
  if (!tinygltf::IsDataURI(uri)) {
    context.fail(where,
                 "a data: URI must be base64 of type application/octet-stream, application/gltf-buffer, "
                 "image/png, image/jpeg, image/bmp or image/gif");
  }
  const std::size_t comma = uri.find(',');
  return base64_bytes(std::string_view(uri).substr(comma + 1), where, context);
}

// A URI naming a file beside the asset: resolved and checked to exist.
fs::path external_file(const std::string& uri, const std::string& where, const LoadContext& context) {
  if (has_scheme(uri)) context.fail(where, fmt::format("\"{}\": pace reads files beside the asset, not URLs", uri));
  if (!context.options.read_external_files) {
    context.fail(where, fmt::format("\"{}\": external files are not read here (only data: URIs)", uri));
  }
  const std::string decoded = percent_decoded(uri, where, context);
  if (decoded.empty()) context.fail(where, "expected a file name, got an empty URI");
  const fs::path path = context.directory / decoded;
  std::error_code error;
  if (!fs::is_regular_file(path, error)) context.fail(where, fmt::format("file \"{}\" not found", path.string()));
  return path;
}

void check_version(const json& root, const LoadContext& context) {
  const json* asset = member(root, "asset");
  if (asset == nullptr) context.fail("/", "missing required key \"asset\" (not a glTF 2.0 file?)");
  if (!asset->is_object()) context.fail("/asset", "expected an object, got " + describe(*asset));
  const std::string* version = optional_string(*asset, "version", "/asset", context);
  if (version == nullptr) context.fail("/asset", "missing required key \"version\"");
  if (version->rfind("2.", 0) != 0) {
    context.fail("/asset/version", fmt::format("glTF version \"{}\"; pace reads glTF 2.x", *version));
  }
}

void check_required_extensions(const json& root, const LoadContext& context) {
  const json* required = member(root, "extensionsRequired");
  if (required == nullptr) return;
  if (!required->is_array()) context.fail("/extensionsRequired", "expected an array, got " + describe(*required));
  for (std::size_t i = 0; i < required->size(); ++i) {
    const std::string where = pointer("extensionsRequired", i);
    if (!(*required)[i].is_string()) context.fail(where, "expected a string, got " + describe((*required)[i]));
    const std::string name = (*required)[i].get<std::string>();
    if (std::find(std::begin(supported_extensions), std::end(supported_extensions), name) !=
        std::end(supported_extensions)) {
      continue;
    }
    const std::string what = name == "KHR_draco_mesh_compression" ? " (Draco-compressed meshes)"
                             : name == "EXT_meshopt_compression"  ? " (meshoptimizer-compressed buffers)"
                             : name == "KHR_texture_basisu"       ? " (Basis Universal KTX2 textures)"
                                                                  : "";
    context.fail(where, fmt::format("the file requires extension \"{}\"{}, which pace does not read; it reads {}", name,
                                    what, fmt::join(supported_extensions, ", ")));
  }
}

}  // namespace

std::string describe(const json& value) {
  switch (value.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return value.get<bool>() ? "true" : "false";
    case json::value_t::string: return "the string " + value.dump();
    case json::value_t::array: return fmt::format("an array of {}", value.size());
    case json::value_t::object: return "an object";
    default: return value.dump();
  }
}

std::string tinygltf_decoded_uri(const std::string& uri) {
  std::string result;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '+') {
      result += ' ';
    } else if (uri[i] == '%' && uri.size() > i + 2) {
      const auto hex = [](char c) -> int {
        return std::isdigit(static_cast<unsigned char>(c))
                   ? c - '0'
                   : (std::tolower(static_cast<unsigned char>(c)) - 'a' + 10) & 15;
      };
      result += static_cast<char>(hex(uri[i + 1]) << 4 | hex(uri[i + 2]));
      i += 2;
    } else {
      result += uri[i];
    }
  }
  return result;
}

nlohmann::json parse_json(std::span<const std::uint8_t> bytes, const LoadContext& context) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  const auto place = [&](std::size_t offset) {
    const base::TextPlace where = base::place_in_text(text, offset);
    return fmt::format("{}:{}", where.line, where.column);
  };
  // Deeply nested arrays cost stack when they are taken apart (here and in tinygltf): refuse them
  // before parsing. Brackets inside strings do not count.
  if (const auto too_deep = base::first_too_deep(text, max_json_depth)) {
    context.fail(place(*too_deep), fmt::format("invalid JSON: nesting deeper than {} levels", max_json_depth));
  }
  auto parsed = base::parse_json_text(text);
  if (const auto* failure = std::get_if<base::JsonParseFailure>(&parsed)) {
    if (failure->kind == base::JsonParseFailure::Kind::syntax) {
      std::string message = failure->what;
      const std::size_t colon = message.rfind(": ");
      if (colon != std::string::npos) message = message.substr(colon + 2);
      context.fail(place(*failure->offset), "invalid JSON: " + message);
    }
    context.fail(failure->offset ? place(*failure->offset) : "",
                 "invalid JSON: " + failure->reason + "; expected a finite number");
  }
  return std::move(std::get<json>(parsed));
}

ExternalFiles check_document(const json& root, std::optional<std::uint64_t> bin_bytes, const LoadContext& context) {
  if (!root.is_object()) context.fail("/", "expected an object, got " + describe(root));
  check_version(root, context);
  check_required_extensions(root, context);
  check_schema_types(root, context);
  ExternalFiles files;

  std::vector<std::uint64_t> buffer_lengths;
  const std::vector<const json*> buffers = objects_of(root, "buffers", context);
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    const json& buffer = *buffers[i];
    const std::string where = pointer("buffers", i);
    const json* length_value = member(buffer, "byteLength");
    if (length_value == nullptr) context.fail(where, "missing required key \"byteLength\"");
    const std::uint64_t length = whole_number(*length_value, where + "/byteLength", 1, max_byte_count, context);
    buffer_lengths.push_back(length);
    const std::string* uri = optional_string(buffer, "uri", where, context);
    if (uri == nullptr) {
      if (!bin_bytes || i != 0) {
        context.fail(where, bin_bytes ? "no \"uri\": only the first buffer of a .glb is its BIN chunk"
                                      : "no \"uri\" (only a .glb's first buffer may have none)");
      }
      if (length > *bin_bytes) {
        context.fail(where + "/byteLength",
                     fmt::format("{} bytes, more than the {} of the GLB's BIN chunk", length, *bin_bytes));
      }
    } else if (uri->rfind("data:", 0) == 0) {
      const std::uint64_t held = data_uri_bytes(*uri, where + "/uri", context);
      if (held != length) {
        context.fail(where, fmt::format("the data: URI holds {} bytes but byteLength is {}", held, length));
      }
    } else {
      const fs::path path = external_file(*uri, where + "/uri", context);
      std::error_code error;
      const std::uint64_t size = fs::file_size(path, error);
      if (error || size < length) {
        context.fail(where, fmt::format("\"{}\" has {} bytes, fewer than its byteLength {}", path.string(),
                                        error ? 0 : size, length));
      }
      files[tinygltf_decoded_uri(*uri)] = {path, length};
    }
  }

  const std::vector<const json*> views = objects_of(root, "bufferViews", context);
  for (std::size_t i = 0; i < views.size(); ++i) {
    const json& view = *views[i];
    const std::string where = pointer("bufferViews", i);
    const json* buffer_value = member(view, "buffer");
    if (buffer_value == nullptr) context.fail(where, "missing required key \"buffer\"");
    if (buffers.empty()) context.fail(where + "/buffer", "the file has no buffers");
    const std::uint64_t buffer = whole_number(*buffer_value, where + "/buffer", 0, buffers.size() - 1, context);
    const json* length_value = member(view, "byteLength");
    if (length_value == nullptr) context.fail(where, "missing required key \"byteLength\"");
    const std::uint64_t length = whole_number(*length_value, where + "/byteLength", 1, max_byte_count, context);
    const std::uint64_t offset = optional_whole_number(view, "byteOffset", where, 0, 0, max_byte_count, context);
    if (offset + length > buffer_lengths[buffer]) {
      context.fail(where, fmt::format("bytes {} to {} are past the end of buffer {} ({} bytes)", offset,
                                      offset + length, buffer, buffer_lengths[buffer]));
    }
    const std::uint64_t stride = optional_whole_number(view, "byteStride", where, 0, 4, 252, context);
    if (stride % 4 != 0) context.fail(where + "/byteStride", fmt::format("{} is not a multiple of 4", stride));
  }

  const std::vector<const json*> images = objects_of(root, "images", context);
  for (std::size_t i = 0; i < images.size(); ++i) {
    const json& image = *images[i];
    const std::string where = pointer("images", i);
    const std::string* uri = optional_string(image, "uri", where, context);
    const json* view = member(image, "bufferView");
    if ((uri == nullptr) == (view == nullptr))
      context.fail(where, "expected exactly one of \"uri\" and \"bufferView\"");
    if (view != nullptr) {
      if (views.empty()) context.fail(where + "/bufferView", "the file has no buffer views");
      whole_number(*view, where + "/bufferView", 0, views.size() - 1, context);
    } else if (uri->rfind("data:", 0) == 0) {
      data_uri_bytes(*uri, where + "/uri", context);
    } else {
      files[tinygltf_decoded_uri(*uri)] = {external_file(*uri, where + "/uri", context), 0};
    }
  }
  // tinygltf refuses these itself, without saying where.
  const std::vector<const json*> cameras = objects_of(root, "cameras", context);
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const std::string where = pointer("cameras", i);
    const std::string* type = optional_string(*cameras[i], "type", where, context);
    if (type == nullptr) context.fail(where, "missing required key \"type\"");
    if (*type != "perspective" && *type != "orthographic") {
      context.fail(where + "/type",
                   fmt::format("unknown camera type \"{}\" (expected perspective or orthographic)", *type));
    }
    const json* parameters = member(*cameras[i], type->c_str());
    if (parameters == nullptr || !parameters->is_object()) {
      context.fail(where, fmt::format("a {} camera needs an object \"{}\"", *type, *type));
    }
  }
  return files;
}

}  // namespace pace::gltf
