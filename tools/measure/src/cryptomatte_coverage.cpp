#include "pace/measure/cryptomatte_coverage.h"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string_view>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "pace/base/closest_match.h"
#include "pace/base/input_error.h"
#include "pace/world/render_limits.h"

namespace pace::measure {
namespace {

constexpr std::string_view object_layer_suffix = "CryptoObject";

// OpenImageIO's messages may span lines; a bad-input message is one.
std::string first_message_line(std::string text) {
  if (const auto end = text.find('\n'); end != std::string::npos) text.resize(end);
  return text.empty() ? "cannot be read" : text;
}

bool ends_with_object_layer(std::string_view layer) {
  return layer.size() >= object_layer_suffix.size() &&
         layer.substr(layer.size() - object_layer_suffix.size()) == object_layer_suffix &&
         (layer.size() == object_layer_suffix.size() || layer[layer.size() - object_layer_suffix.size() - 1] == '.');
}

// The Cryptomatte layers' names of a header, and the object layer's metadata prefix
// ("cryptomatte/<key>/").
struct LayerMetadata {
  std::vector<std::string> layers;  // every "cryptomatte/<key>/name"
  std::string name;                 // the object layer's, empty when there is none
  std::string prefix;
};

LayerMetadata find_object_layer(const OIIO::ImageSpec& spec) {
  LayerMetadata found;
  constexpr std::string_view start = "cryptomatte/", end = "/name";
  for (const OIIO::ParamValue& attribute : spec.extra_attribs) {
    const std::string_view key = attribute.name().string();
    if (key.size() <= start.size() + end.size() || !key.starts_with(start) || !key.ends_with(end)) continue;
    if (attribute.type() != OIIO::TypeString) continue;
    const std::string layer = attribute.get_string();
    found.layers.push_back(layer);
    if (found.name.empty() && ends_with_object_layer(layer)) {
      found.name = layer;
      found.prefix = std::string(key.substr(0, key.size() - end.size() + 1));
    }
  }
  return found;
}

// The channel indices of a layer's rank groups, in group order: each {R, G, B, A} = {ID, coverage,
// ID, coverage}. Channel names "<layer>NN.R" (also lower-case r, g, b, a).
std::vector<std::array<int, 4>> rank_channels(const OIIO::ImageSpec& spec, const std::string& layer) {
  std::map<int, std::array<int, 4>> groups;
  for (int c = 0; c < spec.nchannels; ++c) {
    const std::string_view name = spec.channel_name(c);
    if (name.size() != layer.size() + 4 || !name.starts_with(layer) || name[layer.size() + 2] != '.') continue;
    int group = 0;
    const char* digits = name.data() + layer.size();
    if (std::from_chars(digits, digits + 2, group).ptr != digits + 2) continue;
    const std::string_view components = "RGBA", lower = "rgba";
    const char component = name.back();
    const auto index =
        components.find(component) != std::string_view::npos ? components.find(component) : lower.find(component);
    if (index == std::string_view::npos) continue;
    groups.try_emplace(group, std::array<int, 4>{-1, -1, -1, -1}).first->second[index] = c;
  }
  std::vector<std::array<int, 4>> result;
  for (const auto& [group, channels] : groups) {
    for (const int c : channels)
      if (c < 0) return {};
    result.push_back(channels);
  }
  return result;
}

// The manifest's IDs of `objects`, as the bits of their float IDs.
std::vector<std::uint32_t> manifest_ids(const std::string& file, const OIIO::ImageSpec& spec,
                                        const LayerMetadata& layer, const std::vector<std::string>& objects) {
  const std::string attribute = layer.prefix + "manifest";
  const std::string text = spec.get_string_attribute(attribute);
  if (text.empty()) {
    throw base::InputError(
        fmt::format("{}: {}: no manifest (expected a JSON object of name: ID in the header)", file, attribute));
  }
  const nlohmann::json manifest = nlohmann::json::parse(text, nullptr, false);
  if (!manifest.is_object())
    throw base::InputError(fmt::format("{}: {}: expected a JSON object of name: ID", file, attribute));
  std::vector<std::string> names;
  for (const auto& [name, value] : manifest.items()) names.push_back(name);
  std::vector<std::uint32_t> ids;
  for (const std::string& object : objects) {
    const auto found = manifest.find(object);
    if (found == manifest.end()) {
      const std::string where = fmt::format("--object (Cryptomatte layer \"{}\")", layer.name);
      throw base::InputError(fmt::format("{}: {}", file, base::unknown_value_message(where, object, names)));
    }
    const std::string hex = found->is_string() ? found->get<std::string>() : std::string();
    std::uint32_t bits = 0;
    const auto parsed = std::from_chars(hex.data(), hex.data() + hex.size(), bits, 16);
    if (hex.size() != 8 || parsed.ptr != hex.data() + hex.size()) {
      throw base::InputError(
          fmt::format("{}: {}/{}: expected 8 hex digits of the ID, got {}", file, attribute, object, found->dump()));
    }
    ids.push_back(bits);
  }
  return ids;
}

void check_window(const std::string& file, const char* what, int width, int height) {
  if (width < 1 || height < 1 || width > world::max_image_side || height > world::max_image_side) {
    throw base::InputError(fmt::format("{}: the {} window is {}x{}; expected sides from 1 to {} pixels", file, what,
                                       width, height, world::max_image_side));
  }
}

}  // namespace

std::vector<CoverageImage> read_object_coverage(const std::string& file, const std::vector<std::string>& objects) {
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(file);
  if (!input) throw base::InputError(fmt::format("{}: {}", file, first_message_line(OIIO::geterror())));
  // Multi-part EXRs: the first part that holds an object layer.
  LayerMetadata layer;
  int subimage = 0;
  std::vector<std::string> layers;
  for (int part = 0; input->seek_subimage(part, 0); ++part) {
    layer = find_object_layer(input->spec());
    layers.insert(layers.end(), layer.layers.begin(), layer.layers.end());
    if (!layer.name.empty()) {
      subimage = part;
      break;
    }
  }
  if (layer.name.empty()) {
    throw base::InputError(
        layers.empty()
            ? fmt::format("{}: no Cryptomatte (expected header attributes cryptomatte/<key>/name; render with "
                          "--aov cryptomatte)",
                          file)
            : fmt::format("{}: no Cryptomatte object layer (\"...CryptoObject\"); the file has {}", file,
                          fmt::format("\"{}\"", fmt::join(layers, "\", \""))));
  }
  input->seek_subimage(subimage, 0);
  const OIIO::ImageSpec spec = input->spec();
  const std::vector<std::uint32_t> ids = manifest_ids(file, spec, layer, objects);
  const std::vector<std::array<int, 4>> groups = rank_channels(spec, layer.name);
  if (groups.empty()) {
    throw base::InputError(
        fmt::format("{}: layer \"{}\": no channels {}00.R, .G, .B, .A", file, layer.name, layer.name));
  }
  check_window(file, "display", spec.full_width, spec.full_height);
  check_window(file, "data", spec.width, spec.height);

  // The channels from the first rank's to the last's, read at once (Cryptomatte keeps them together).
  int first = spec.nchannels, last = 0;
  for (const auto& group : groups)
    for (const int c : group) first = std::min(first, c), last = std::max(last, c);
  const auto count = static_cast<std::size_t>(last - first + 1);
  const auto pixels = static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height);
  std::vector<float> values(pixels * count);
  if (!input->read_image(subimage, 0, first, last + 1, OIIO::TypeFloat, values.data()))
    throw base::InputError(fmt::format("{}: {}", file, first_message_line(input->geterror())));

  std::vector<CoverageImage> result;
  for (std::size_t o = 0; o < objects.size(); ++o) {
    CoverageImage image{spec.full_width,
                        spec.full_height,
                        spec.x - spec.full_x,
                        spec.y - spec.full_y,
                        spec.width,
                        spec.height,
                        std::vector<float>(pixels, 0.0f)};
    for (std::size_t p = 0; p < pixels; ++p) {
      const float* pixel = &values[p * count];
      for (const auto& group : groups) {
        for (const int rank : {0, 2}) {
          if (std::bit_cast<std::uint32_t>(pixel[group[rank] - first]) != ids[o]) continue;
          const float coverage = pixel[group[rank + 1] - first];
          if (!std::isfinite(coverage)) {
            throw base::InputError(
                fmt::format("{}: pixel ({}, {}): coverage {} of \"{}\" in {}: expected a finite "
                            "number",
                            file, spec.x + static_cast<int>(p % spec.width), spec.y + static_cast<int>(p / spec.width),
                            coverage, objects[o], spec.channel_name(group[rank + 1])));
          }
          image.coverage[p] += coverage;
        }
      }
    }
    result.push_back(std::move(image));
  }
  return result;
}

}  // namespace pace::measure
