// The pass picker's data (pass_previews.h) of hand-made EXR frames, against values derived by hand
// from the encodings its header gives: depth normalised over the whole sequence, not per frame,
// motion magnitude over the sequence's greatest, the matte's ranks, and refusals.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <zlib.h>
#include <catch2/catch.hpp>

#include "pace/base/input_error.h"
#include "pace/image/cryptomatte.h"
#include "pace/review/pass_previews.h"
#include "scratch_directory.h"

namespace {

using pace::review::pass_previews_json;
using pace::review::PassSource;

constexpr float no_hit = std::numeric_limits<float>::infinity();

// A 3×1 frame: R, G, B, A, Z, motion.X, motion.Y and, with `matte`, <layer>00.R/G/B/A (.r/g/b/a
// in `lower_case`, as Blender writes them) whose pixel 0 is 0.75 of "a" (rank 0) and 0.25 of "b"
// (rank 1), the rest wholly "b".
void write_frame(const std::string& path, const float (&z)[3], const float (&motion_x)[3], bool matte,
                 const std::string& layer = "CryptoObject", bool lower_case = false) {
  std::vector<std::string> names = {"R", "G", "B", "A", "Z", "motion.X", "motion.Y"};
  if (matte)
    for (const char* c :
         lower_case ? std::vector<const char*>{"r", "g", "b", "a"} : std::vector<const char*>{"R", "G", "B", "A"})
      names.push_back(layer + "00." + c);
  OIIO::ImageSpec spec(3, 1, static_cast<int>(names.size()), OIIO::TypeFloat);
  spec.channelnames = names;
  if (matte)
    for (const auto& [key, value] : pace::image::cryptomatte_attributes(layer, {"a", "b"})) spec.attribute(key, value);
  OIIO::ImageBuf image(spec);
  const float a = pace::image::cryptomatte_id("a"), b = pace::image::cryptomatte_id("b");
  for (int x = 0; x < 3; ++x) {
    std::vector<float> pixel = {0.5f, 0.5f, 0.5f, 1, z[x], motion_x[x], 0};
    if (matte) {
      if (x == 0)
        pixel.insert(pixel.end(), {a, 0.75f, b, 0.25f});
      else
        pixel.insert(pixel.end(), {b, 1.0f, 0, 0});
    }
    image.setpixel(x, 0, pixel.data());
  }
  REQUIRE(image.write(path));
}

// base64, then zlib, then each 3-pixel row's differences undone: the planes as the page reads them.
std::vector<int> planes_of(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string bytes;
  unsigned bits = 0;
  int count = 0;
  for (const char c : text) {
    if (c == '=') break;
    bits = (bits << 6) | static_cast<unsigned>(alphabet.find(c));
    if ((count += 6) >= 8) bytes += static_cast<char>((bits >> (count -= 8)) & 0xff);
  }
  std::vector<unsigned char> planes(64);
  uLongf size = planes.size();
  REQUIRE(uncompress(planes.data(), &size, reinterpret_cast<const Bytef*>(bytes.data()), bytes.size()) == Z_OK);
  std::vector<int> values;
  for (uLongf at = 0; at < size; ++at) {
    const int left = at % 3 == 0 ? 0 : values.back();
    values.push_back((planes[at] + left) & 0xff);
  }
  return values;
}

}  // namespace

TEST_CASE("pass previews: depth and motion are normalised over the whole sequence", "[review]") {
  const pace::test::ScratchDirectory scratch;
  // Frame 1 spans depths 2..5, frame 2 6..10: the sequence 2..10.
  write_frame(scratch.file("f.0001.exr"), {2, 5, no_hit}, {3, 0, 0}, true);
  write_frame(scratch.file("f.0002.exr"), {6, 10, 9}, {0, 4, 6}, true);
  // The same levels whether every frame is kept from its one reading, only the first (a frame keeps
  // 3 px x (4 + 4 + 2 ranks x 6) = 60 bytes) or none (every frame read twice).
  const std::size_t kept_bytes_limit = GENERATE(values<std::size_t>({pace::review::default_kept_pass_bytes, 60, 0}));
  CAPTURE(kept_bytes_limit);
  const nlohmann::json data =
      pass_previews_json({{1, scratch.file("f.0001.exr")}, {2, scratch.file("f.0002.exr")}}, 3, 1, kept_bytes_limit);
  REQUIRE(data.is_object());
  CHECK(data["depth"]["near"] == 2.0);
  CHECK(data["depth"]["far"] == 10.0);
  CHECK(data["motion"]["max"] == 6.0);
  CHECK_FALSE(data.contains("normal"));
  // 1 + round(254 (10 − Z) / 8); 0 where nothing is hit. Per frame, frame 1 would be 255, 1, 0.
  CHECK(planes_of(data["frames"][0]["depth"]) == std::vector<int>{255, 160, 0});  // 254 · 5/8 = 158.75
  CHECK(planes_of(data["frames"][1]["depth"]) == std::vector<int>{128, 1, 33});   // 127, 0, 31.75
  // round(255 |m| / 6)
  CHECK(planes_of(data["frames"][0]["motion"]) == std::vector<int>{128, 0, 0});  // 127.5
  CHECK(planes_of(data["frames"][1]["motion"]) == std::vector<int>{0, 170, 255});
  // The matte: ranks 0 and 1 in use (rank 2 never covers), objects a = 1, b = 2, low byte, high
  // byte, round(255 coverage) per rank.
  CHECK(data["matte"]["objects"] == nlohmann::json({"a", "b"}));
  CHECK(data["matte"]["ranks"] == 2);
  CHECK(planes_of(data["frames"][0]["matte"]) ==
        std::vector<int>{1, 2, 2, 0, 0, 0, 191, 255, 255, 2, 0, 0, 0, 0, 0, 64, 0, 0});  // 191.25, 63.75
}

TEST_CASE("pass previews: a Blender matte, a view layer's CryptoObject in lower case, reads as pace's", "[review]") {
  const pace::test::ScratchDirectory scratch;
  write_frame(scratch.file("f.0001.exr"), {2, 5, 7}, {0, 0, 0}, true, "ViewLayer.CryptoObject", true);
  const nlohmann::json data = pass_previews_json({{1, scratch.file("f.0001.exr")}}, 3, 1);
  REQUIRE(data.is_object());
  CHECK(data["matte"]["layer"] == "ViewLayer.CryptoObject");
  CHECK(data["matte"]["objects"] == nlohmann::json({"a", "b"}));
  CHECK(data["matte"]["ranks"] == 2);
  // As the upper-case frame above: a = 1, b = 2; round(255 · 0.75) = 191, round(255 · 0.25) = 64.
  CHECK(planes_of(data["frames"][0]["matte"]) ==
        std::vector<int>{1, 2, 2, 0, 0, 0, 191, 255, 255, 2, 0, 0, 0, 0, 0, 64, 0, 0});
}

TEST_CASE("pass previews: none for frames without passes, refusals for frames that differ", "[review]") {
  const pace::test::ScratchDirectory scratch;
  CHECK(pass_previews_json({{1, scratch.file("f.0001.png")}}, 3, 1).is_null());
  write_frame(scratch.file("f.0001.exr"), {2, 5, 7}, {0, 0, 0}, true);
  write_frame(scratch.file("f.0002.exr"), {2, 5, 7}, {0, 0, 0}, false);
  const std::vector<PassSource> mixed = {{1, scratch.file("f.0001.exr")}, {2, scratch.file("f.0002.exr")}};
  CHECK_THROWS_AS(pass_previews_json(mixed, 3, 1), pace::base::InputError);
  CHECK_THROWS_WITH(pass_previews_json(mixed, 3, 1),
                    Catch::Contains("f.0002.exr: has depth (Z), motion (motion.X, motion.Y), but frame 1 has"));
  CHECK_THROWS_WITH(pass_previews_json({{1, scratch.file("f.0001.exr")}}, 4, 1),
                    Catch::Contains("f.0001.exr: 3×1, but the review's frames are 4×1"));
}
