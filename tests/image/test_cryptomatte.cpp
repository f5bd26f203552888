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
#include "reference_murmur3.h"

using namespace pace::image;
using pace::test::reference_murmur3;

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
  std::snprintf(hex, sizeof hex, "%08x", reference_murmur3("CryptoMaterial", 0));
  CHECK(cryptomatte_key("CryptoMaterial") == std::string(hex, 7));
  CHECK(cryptomatte_key(cryptomatte_material_layer) == std::string(hex, 7));
}

TEST_CASE("the reference ID conversion gives the specification's manifest examples", "[cryptomatte]") {
  // The IDs other tests expect come from this reference, so it is held to the published values.
  CHECK(std::bit_cast<std::uint32_t>(pace::test::reference_cryptomatte_id("bunny")) == 0x13851a76u);
  CHECK(std::bit_cast<std::uint32_t>(pace::test::reference_cryptomatte_id("default")) == 0x42c9679fu);
  CHECK(std::bit_cast<std::uint32_t>(pace::test::reference_cryptomatte_id("bunny_porcelain_mat")) == 0xb24b26d4u);
}

TEST_CASE("the CryptoMaterial layer follows CryptoObject when the scene has materials", "[cryptomatte]") {
  const std::vector<std::string> names = aov_channel_names(parse_aov_list("cryptomatte,motion"), true);
  REQUIRE(names.size() == 26);
  CHECK(names[1] == "motion.Y");
  CHECK(names[2] == "CryptoObject00.R");
  CHECK(names[14] == "CryptoMaterial00.R");
  CHECK(names[25] == "CryptoMaterial02.A");
  CHECK(aov_channel_names(parse_aov_list("depth"), true) == std::vector<std::string>{"Z"});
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
