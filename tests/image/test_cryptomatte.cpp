// Cryptomatte's IDs, keys and manifest against the specification's published examples, and pace's
// MurmurHash3 against one written here from Austin Appleby's description, itself checked on
// MurmurHash3_x86_32's published test vectors.
#include <bit>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "pace/image/aov.h"
#include "pace/image/cryptomatte.h"
#include "pace/image/murmur_hash3.h"

using namespace pace::image;

namespace {

// MurmurHash3_x86_32, written anew: 4-byte little-endian blocks mixed into h, the 1 to 3 tail
// bytes mixed once, then the length and the final avalanche.
std::uint32_t reference_murmur3(const std::string& key, std::uint32_t seed) {
  const auto rotl = [](std::uint32_t x, unsigned r) { return (x << r) | (x >> (32u - r)); };
  const auto scramble = [&](std::uint32_t k) { return rotl(k * 0xcc9e2d51u, 15) * 0x1b873593u; };
  std::uint32_t h = seed;
  std::size_t i = 0;
  for (; i + 4 <= key.size(); i += 4) {
    std::uint32_t k = 0;
    for (int b = 3; b >= 0; --b) k = (k << 8) | static_cast<unsigned char>(key[i + static_cast<std::size_t>(b)]);
    h = rotl(h ^ scramble(k), 13) * 5 + 0xe6546b64u;
  }
  if (i < key.size()) {
    std::uint32_t k = 0;
    for (std::size_t b = key.size(); b-- > i;) k = (k << 8) | static_cast<unsigned char>(key[b]);
    h ^= scramble(k);
  }
  h ^= static_cast<std::uint32_t>(key.size());
  h = (h ^ (h >> 16)) * 0x85ebca6bu;
  h = (h ^ (h >> 13)) * 0xc2b2ae35u;
  return h ^ (h >> 16);
}

}  // namespace

TEST_CASE("the reference MurmurHash3 gives the published test vectors", "[cryptomatte]") {
  CHECK(reference_murmur3("", 0) == 0u);
  CHECK(reference_murmur3("", 1) == 0x514E28B7u);
  CHECK(reference_murmur3("", 0xffffffffu) == 0x81F16F39u);
  CHECK(reference_murmur3(std::string(4, '\0'), 0) == 0x2362F9DEu);
  CHECK(reference_murmur3("aaaa", 0x9747b28cu) == 0x5A97808Au);
  CHECK(reference_murmur3("Hello, world!", 0x9747b28cu) == 0x24884CBAu);
  CHECK(reference_murmur3("The quick brown fox jumps over the lazy dog", 0x9747b28cu) == 0x2FA826CDu);
}

TEST_CASE("pace's MurmurHash3 agrees with the reference on every length and tail", "[cryptomatte]") {
  std::string key;
  for (int length = 0; length < 70; ++length) {
    for (const std::uint32_t seed : {0u, 1u, 0x9747b28cu})
      CHECK(murmur_hash3_32(key, seed) == reference_murmur3(key, seed));
    key.push_back(static_cast<char>(0x20 + (length * 37) % 200));  // bytes above 0x7f too
  }
  CHECK(murmur_hash3_32("The quick brown fox jumps over the lazy dog", 0x9747b28cu) == 0x2FA826CDu);
}

TEST_CASE("IDs and the manifest match the specification's examples", "[cryptomatte]") {
  // The specification's manifest example: {"bunny":"13851a76", "default":"42c9679f"}, and
  // {"bunny_porcelain_mat":"b24b26d4"}.
  CHECK(cryptomatte_hex(cryptomatte_id("bunny")) == "13851a76");
  CHECK(cryptomatte_hex(cryptomatte_id("default")) == "42c9679f");
  CHECK(cryptomatte_hex(cryptomatte_id("bunny_porcelain_mat")) == "b24b26d4");
  CHECK(cryptomatte_manifest({"default", "bunny", "bunny"}) == R"({"bunny":"13851a76","default":"42c9679f"})");
  // uint32_to_float32: the bits, the exponent clamped to 1..254 (no zero, denormal, inf or NaN).
  CHECK(std::bit_cast<std::uint32_t>(cryptomatte_id_from_hash(0x00000000u)) == 0x00800000u);
  CHECK(std::bit_cast<std::uint32_t>(cryptomatte_id_from_hash(0x807fffffu)) == 0x80ffffffu);
  CHECK(std::bit_cast<std::uint32_t>(cryptomatte_id_from_hash(0x7f800001u)) == 0x7f000001u);
  CHECK(std::bit_cast<std::uint32_t>(cryptomatte_id_from_hash(0x12345678u)) == 0x12345678u);
  // The key is the first 7 hex digits of the layer name's hash.
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08x", reference_murmur3("CryptoObject", 0));
  CHECK(cryptomatte_key("CryptoObject") == std::string(hex, 7));
}

TEST_CASE("the CryptoObject layer has 3 RGBA groups of rank pairs, after the other passes", "[cryptomatte]") {
  const std::vector<std::string> names = aov_channel_names(parse_aov_list("cryptomatte,depth"));
  REQUIRE(names.size() == 13);
  CHECK(names[0] == "Z");
  CHECK(names[1] == "CryptoObject00.R");
  CHECK(names[4] == "CryptoObject00.A");
  CHECK(names[12] == "CryptoObject02.A");
  const auto attributes = cryptomatte_attributes("CryptoObject", {"ball"});
  const std::string prefix = "cryptomatte/" + cryptomatte_key("CryptoObject") + "/";
  REQUIRE(attributes.size() == 4);
  CHECK(attributes[0] == std::pair<std::string, std::string>{prefix + "name", "CryptoObject"});
  CHECK(attributes[1] == std::pair<std::string, std::string>{prefix + "hash", "MurmurHash3_32"});
  CHECK(attributes[2] == std::pair<std::string, std::string>{prefix + "conversion", "uint32_to_float32"});
  CHECK(attributes[3].first == prefix + "manifest");
}
