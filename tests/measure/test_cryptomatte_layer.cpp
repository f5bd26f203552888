// The one reader of a Cryptomatte layer's layout (cryptomatte_layer.h) on EXR headers the test
// writes through OpenImageIO and reads back: Blender's "<ViewLayer>.CryptoObject" with lower-case
// channels beside another Cryptomatte layer, pace's "CryptoObject" in upper case, manifests typed by
// hand. The expected layout is read off the channel names written (OpenEXR may store channels in
// another order, so ranks are checked by the names of the channels they point at).
#include <catch2/catch.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "pace/base/input_error.h"
#include "pace/measure/cryptomatte_coverage.h"
#include "pace/measure/cryptomatte_header_oiio.h"
#include "pace/measure/cryptomatte_layer.h"
#include "scratch_directory.h"

namespace {

using pace::measure::CryptomatteLayer;
using pace::test::ScratchDirectory;
using Attributes = std::vector<std::pair<std::string, std::string>>;

// A 2×1 frame of `channels` (zeros) with the string attributes given, as read back from the file
// by pace's readers of frames (cryptomatte_header(): its channel names and string attributes; an
// attribute of another type is none of them: the int "name" below names no layer).
pace::measure::CryptomatteHeader written_header(const std::string& path, const std::vector<std::string>& channels,
                                                const Attributes& attributes) {
  OIIO::ImageSpec spec(2, 1, static_cast<int>(channels.size()), OIIO::TypeFloat);
  spec.channelnames = channels;
  for (const auto& [name, value] : attributes) spec.attribute(name, value);
  spec.attribute("cryptomatte/9999999/name", 7);  // not a string: no layer's name
  const std::vector<float> values(2 * channels.size(), 0.0f);
  std::unique_ptr<OIIO::ImageOutput> output = OIIO::ImageOutput::create(path);
  REQUIRE(output);
  REQUIRE(output->open(path, spec));
  REQUIRE(output->write_image(OIIO::TypeFloat, values.data()));
  REQUIRE(output->close());
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path);
  REQUIRE(input);
  return pace::measure::cryptomatte_header(input->spec());
}

// The ranks as "<ID channel> <coverage channel>".
std::vector<std::string> rank_names(const pace::measure::CryptomatteHeader& header, const CryptomatteLayer& layer) {
  std::vector<std::string> names;
  for (const auto& rank : layer.ranks)
    names.push_back(header.channels.at(static_cast<std::size_t>(rank.id)) + " " +
                    header.channels.at(static_cast<std::size_t>(rank.coverage)));
  return names;
}

std::vector<std::string> group_channels(const std::string& layer, int groups, const std::string& components) {
  std::vector<std::string> names;
  for (int group = 0; group < groups; ++group)
    for (const char component : components)
      names.push_back(layer + (group < 10 ? "0" : "") + std::to_string(group) + "." + component);
  return names;
}

}  // namespace

TEST_CASE("the object layer is a layer named CryptoObject, alone or after a view layer's name and a dot",
          "[cryptomatte_layer]") {
  CHECK(pace::measure::is_cryptomatte_object_layer("CryptoObject"));
  CHECK(pace::measure::is_cryptomatte_object_layer("ViewLayer.CryptoObject"));
  CHECK_FALSE(pace::measure::is_cryptomatte_object_layer("ViewLayerCryptoObject"));
  CHECK_FALSE(pace::measure::is_cryptomatte_object_layer("ViewLayer.CryptoMaterial"));
  CHECK_FALSE(pace::measure::is_cryptomatte_object_layer("CryptoObject.001"));
  CHECK_FALSE(pace::measure::is_cryptomatte_object_layer("Object"));
}

TEST_CASE("a Blender header: the view layer's CryptoObject beside CryptoMaterial, lower-case channels",
          "[cryptomatte_layer]") {
  ScratchDirectory scratch;
  std::vector<std::string> channels = {"R", "G", "B", "A"};
  for (const auto& name : group_channels("ViewLayer.CryptoMaterial", 1, "rgba")) channels.push_back(name);
  for (const auto& name : group_channels("ViewLayer.CryptoObject", 2, "rgba")) channels.push_back(name);
  const pace::measure::CryptomatteHeader spec =
      written_header(scratch.file("blender.exr"), channels,
                     {{"cryptomatte/aaaaaaa/name", "ViewLayer.CryptoMaterial"},
                      {"cryptomatte/bbbbbbb/name", "ViewLayer.CryptoObject"},
                      {"cryptomatte/bbbbbbb/manifest", R"({"Cube":"3f8a1b2c"})"}});
  const CryptomatteLayer layer = pace::measure::find_cryptomatte_object_layer(spec);
  REQUIRE(layer.found());
  CHECK(layer.name == "ViewLayer.CryptoObject");
  CHECK(layer.prefix == "cryptomatte/bbbbbbb/");
  CHECK(layer.manifest_attribute() == "cryptomatte/bbbbbbb/manifest");
  CHECK_THAT(layer.layers, Catch::Matchers::UnorderedEquals(
                               std::vector<std::string>{"ViewLayer.CryptoMaterial", "ViewLayer.CryptoObject"}));
  // Two groups of two ranks: r, g then b, a of group 00, then of group 01.
  CHECK(rank_names(spec, layer) == std::vector<std::string>{"ViewLayer.CryptoObject00.r ViewLayer.CryptoObject00.g",
                                                            "ViewLayer.CryptoObject00.b ViewLayer.CryptoObject00.a",
                                                            "ViewLayer.CryptoObject01.r ViewLayer.CryptoObject01.g",
                                                            "ViewLayer.CryptoObject01.b ViewLayer.CryptoObject01.a"});
  CHECK(pace::measure::read_cryptomatte_manifest(scratch.file("blender.exr"), spec, layer) ==
        std::map<std::string, std::uint32_t>{{"Cube", 0x3f8a1b2cu}});
}

TEST_CASE("a pace header: CryptoObject in upper case, ranks up to the first incomplete group", "[cryptomatte_layer]") {
  ScratchDirectory scratch;
  std::vector<std::string> channels = group_channels("CryptoObject", 3, "RGBA");
  for (const char* name : {"CryptoObject03.R", "CryptoObject03.G", "CryptoObject03.B"}) channels.emplace_back(name);
  const pace::measure::CryptomatteHeader spec =
      written_header(scratch.file("pace.exr"), channels,
                     {{"cryptomatte/1f5a7b3/name", "CryptoObject"},
                      {"cryptomatte/1f5a7b3/manifest", R"({"ball":"3f8a1b2c","wall/2":"40490FDB"})"}});
  const CryptomatteLayer layer = pace::measure::find_cryptomatte_object_layer(spec);
  CHECK(layer.name == "CryptoObject");
  CHECK(layer.prefix == "cryptomatte/1f5a7b3/");
  // Groups 00 to 02 (6 ranks); 03 lacks A.
  CHECK(rank_names(spec, layer) ==
        std::vector<std::string>{"CryptoObject00.R CryptoObject00.G", "CryptoObject00.B CryptoObject00.A",
                                 "CryptoObject01.R CryptoObject01.G", "CryptoObject01.B CryptoObject01.A",
                                 "CryptoObject02.R CryptoObject02.G", "CryptoObject02.B CryptoObject02.A"});
  CHECK(pace::measure::read_cryptomatte_manifest(scratch.file("pace.exr"), spec, layer) ==
        std::map<std::string, std::uint32_t>{{"ball", 0x3f8a1b2cu}, {"wall/2", 0x40490fdbu}});
}

TEST_CASE("no object layer, or one without a complete group 00, has no ranks", "[cryptomatte_layer]") {
  ScratchDirectory scratch;
  const pace::measure::CryptomatteHeader material =
      written_header(scratch.file("material.exr"), group_channels("CryptoMaterial", 1, "RGBA"),
                     {{"cryptomatte/aaaaaaa/name", "CryptoMaterial"}});
  const CryptomatteLayer none = pace::measure::find_cryptomatte_object_layer(material);
  CHECK_FALSE(none.found());
  CHECK(none.layers == std::vector<std::string>{"CryptoMaterial"});
  CHECK(none.ranks.empty());
  const pace::measure::CryptomatteHeader partial =
      written_header(scratch.file("partial.exr"), {"CryptoObject00.R", "CryptoObject00.G"},
                     {{"cryptomatte/1f5a7b3/name", "CryptoObject"}});
  const CryptomatteLayer empty = pace::measure::find_cryptomatte_object_layer(partial);
  CHECK(empty.found());
  CHECK(empty.ranks.empty());
}

TEST_CASE("a manifest that is missing, not an object, or holds an ID other than 8 hex digits is refused",
          "[cryptomatte_layer]") {
  ScratchDirectory scratch;
  const std::string path = scratch.file("manifest.exr");
  const auto refusal = [&](const Attributes& manifest) {
    Attributes attributes = {{"cryptomatte/1f5a7b3/name", "CryptoObject"}};
    attributes.insert(attributes.end(), manifest.begin(), manifest.end());
    const pace::measure::CryptomatteHeader spec =
        written_header(path, group_channels("CryptoObject", 1, "RGBA"), attributes);
    try {
      (void)pace::measure::read_cryptomatte_manifest(path, spec, pace::measure::find_cryptomatte_object_layer(spec));
    } catch (const pace::base::InputError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  CHECK(refusal({}) == path +
                           ": cryptomatte/1f5a7b3/manifest: no manifest (expected a JSON object of name: ID in the "
                           "header)");
  CHECK(refusal({{"cryptomatte/1f5a7b3/manifest", R"(["3f8a1b2c"])"}}) ==
        path + ": cryptomatte/1f5a7b3/manifest: expected a JSON object of name: ID");
  CHECK(refusal({{"cryptomatte/1f5a7b3/manifest", R"({"ball":"3f8a1b2c","a/b":"3f8a1b2"})"}}) ==
        path + ": cryptomatte/1f5a7b3/manifest/a~1b: expected 8 hex digits of the ID, got \"3f8a1b2\"");
  CHECK(refusal({{"cryptomatte/1f5a7b3/manifest", R"({"ball":"3f8a1b2g"})"}}) ==
        path + ": cryptomatte/1f5a7b3/manifest/ball: expected 8 hex digits of the ID, got \"3f8a1b2g\"");
  CHECK(refusal({{"cryptomatte/1f5a7b3/manifest", R"({"ball":12345678})"}}) ==
        path + ": cryptomatte/1f5a7b3/manifest/ball: expected 8 hex digits of the ID, got 12345678");
}

TEST_CASE("speed --from-frames' reader takes only a string attribute as a layer's name", "[cryptomatte_layer]") {
  ScratchDirectory scratch;
  const std::string path = scratch.file("typed.exr");
  // An int under a name key (written_header adds one), and no string name: no Cryptomatte at all.
  (void)written_header(path, group_channels("CryptoObject", 1, "RGBA"), {});
  CHECK_THROWS_WITH(pace::measure::read_object_coverage(path, {"ball"}),
                    Catch::Contains("typed.exr: no Cryptomatte (expected header attributes cryptomatte/<key>/name"));
}
