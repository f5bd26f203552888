#include "pace/measure/cryptomatte_layer.h"

#include <algorithm>
#include <array>
#include <charconv>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "pace/base/input_error.h"
#include "pace/image/cryptomatte.h"

namespace pace::measure {
namespace {

// The channel "<layer>NN.<component>", its component in either case; -1 when absent.
int rank_group_channel(const CryptomatteHeader& header, const std::string& group, char upper) {
  const int index = header.channel_index(group + upper);
  return index >= 0 ? index : header.channel_index(group + static_cast<char>(upper - 'A' + 'a'));
}

}  // namespace

int CryptomatteHeader::channel_index(std::string_view name) const noexcept {
  const auto found = std::find(channels.begin(), channels.end(), name);
  return found == channels.end() ? -1 : static_cast<int>(found - channels.begin());
}

const std::string* CryptomatteHeader::string_attribute(std::string_view name) const noexcept {
  for (const auto& [key, value] : strings)
    if (key == name) return &value;
  return nullptr;
}

bool is_cryptomatte_object_layer(std::string_view layer) noexcept {
  const std::string_view object = image::cryptomatte_object_layer;
  return layer == object ||
         (layer.size() > object.size() && layer.ends_with(object) && layer[layer.size() - object.size() - 1] == '.');
}

CryptomatteLayer find_cryptomatte_object_layer(const CryptomatteHeader& header) {
  CryptomatteLayer found;
  constexpr std::string_view start = "cryptomatte/", end = "/name";
  for (const auto& [name, layer] : header.strings) {
    const std::string_view key = name;
    if (key.size() <= start.size() + end.size() || !key.starts_with(start) || !key.ends_with(end)) continue;
    found.layers.push_back(layer);
    if (!found.found() && is_cryptomatte_object_layer(layer)) {
      found.name = layer;
      found.prefix = std::string(key.substr(0, key.size() - end.size() + 1));
    }
  }
  if (!found.found()) return found;
  for (int group = 0;; ++group) {
    const std::string prefix = fmt::format("{}{:02}.", found.name, group);
    std::array<int, 4> channels{};
    for (std::size_t component = 0; component < channels.size(); ++component)
      channels[component] = rank_group_channel(header, prefix, "RGBA"[component]);
    for (const int c : channels)
      if (c < 0) return found;
    found.ranks.push_back({channels[0], channels[1]});
    found.ranks.push_back({channels[2], channels[3]});
  }
}

std::map<std::string, std::uint32_t> read_cryptomatte_manifest(const std::string& file, const CryptomatteHeader& header,
                                                               const CryptomatteLayer& layer) {
  const std::string attribute = layer.manifest_attribute();
  const std::string* const found = header.string_attribute(attribute);
  const std::string text = found ? *found : std::string();
  if (text.empty()) {
    throw base::InputError(
        fmt::format("{}: {}: no manifest (expected a JSON object of name: ID in the header)", file, attribute));
  }
  const nlohmann::json manifest = nlohmann::json::parse(text, nullptr, false);
  if (!manifest.is_object())
    throw base::InputError(fmt::format("{}: {}: expected a JSON object of name: ID", file, attribute));
  std::map<std::string, std::uint32_t> ids;
  for (const auto& [name, value] : manifest.items()) {
    const std::string hex = value.is_string() ? value.get<std::string>() : std::string();
    std::uint32_t bits = 0;
    const auto parsed = std::from_chars(hex.data(), hex.data() + hex.size(), bits, 16);
    if (hex.size() != 8 || parsed.ec != std::errc() || parsed.ptr != hex.data() + hex.size()) {
      const std::string pointer = (nlohmann::json::json_pointer() / name).to_string();
      throw base::InputError(
          fmt::format("{}: {}{}: expected 8 hex digits of the ID, got {}", file, attribute, pointer, value.dump()));
    }
    ids.emplace(name, bits);
  }
  return ids;
}

}  // namespace pace::measure
