#include "pace/image/cryptomatte.h"

#include <algorithm>
#include <bit>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "pace/image/murmur_hash3.h"

namespace pace::image {

float cryptomatte_id_from_hash(std::uint32_t hash) noexcept {
  const std::uint32_t exponent = std::clamp((hash >> 23) & 0xffu, 1u, 254u);
  return std::bit_cast<float>((hash & 0x807fffffu) | (exponent << 23));
}

float cryptomatte_id(std::string_view name) noexcept { return cryptomatte_id_from_hash(murmur_hash3_32(name)); }

std::string cryptomatte_hex(float id) { return fmt::format("{:08x}", std::bit_cast<std::uint32_t>(id)); }

std::string cryptomatte_key(std::string_view layer) {
  return fmt::format("{:08x}", murmur_hash3_32(layer)).substr(0, 7);
}

std::vector<std::string> cryptomatte_channel_names(std::string_view layer) {
  std::vector<std::string> names;
  for (int group = 0; group < cryptomatte_ranks / 2; ++group)
    for (const char* component : {"R", "G", "B", "A"})
      names.push_back(fmt::format("{}{:02d}.{}", layer, group, component));
  return names;
}

std::string cryptomatte_manifest(std::vector<std::string> names) {
  nlohmann::json manifest = nlohmann::json::object();  // keys sorted
  for (const std::string& name : names) manifest[name] = cryptomatte_hex(cryptomatte_id(name));
  return manifest.dump();
}

std::vector<std::pair<std::string, std::string>> cryptomatte_attributes(std::string_view layer,
                                                                        const std::vector<std::string>& names) {
  const std::string prefix = "cryptomatte/" + cryptomatte_key(layer) + "/";
  return {{prefix + "name", std::string(layer)},
          {prefix + "hash", "MurmurHash3_32"},
          {prefix + "conversion", "uint32_to_float32"},
          {prefix + "manifest", cryptomatte_manifest(names)}};
}

}  // namespace pace::image
