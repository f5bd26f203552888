// The timing editor's file side (timing_editor.h) and the edit guard (edit_guard.h), in process.
// Expected fractions are closed forms: constant speed s/L = (f − 1) / (N − 1), the sine ease
// (1 − cos(π x)) / 2; what a write may change is checked on the JSON as parsed, before and after.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "pace/anim/distance_timing.h"
#include "pace/review/edit_guard.h"
#include "pace/review/timing_editor.h"
#include "scratch_directory.h"

using namespace pace;
using namespace pace::review;
using pace::test::ScratchDirectory;
using pace::test::write_text;

namespace {

// Keys deliberately out of alphabetical order: a write must keep them so.
const char* const editor_scene = R"({
  "frames": {"start": 1, "end": 25},
  "fps": 24,
  "image": {"width": 32, "height": 32, "samples": 1},
  "camera": {"projection": "orthographic", "position": [0, 10, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "height": 12},
  "lights": [{"type": "ambient", "color": [1, 1, 1]}],
  "timings": {"arm": {"knots": [[1, 1], [13, 5], [25, 25]], "slopes": "monotone"}},
  "objects": [
    {"name": "floor", "shape": "plane", "size": [10, 6], "position": [0, -1, 0]},
    {"shape": "sphere", "name": "a/b#c", "radius": 0.5,
     "position": {"path": {"type": "catmull-rom", "points": [[-5, 0, 0], [0, 0, 0], [5, 0, 0]]}}},
    {"name": "eased", "shape": "sphere", "radius": 0.5,
     "position": {"timing": {"type": "ease-in-out", "ease": "sine"},
                  "path": {"type": "catmull-rom", "points": [[-5, 0, 2], [0, 0, 2], [5, 0, 2]]}}},
    {"name": "arm", "shape": "box", "size": [1, 1, 1], "rotation": {"type": "hinge", "axis": [0, 1, 0], "timing": "arm", "angle": {"knots": [[1, 0], [25, 90]]}}}
  ]
}
)";

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct EditorFixture {
  ScratchDirectory scratch;
  std::filesystem::path file = scratch.path() / "scene.json";
  EditorFixture() { write_text(file.string(), editor_scene); }
};

const nlohmann::json::json_pointer timing_pointer("/objects/1/position/timing");

}  // namespace

TEST_CASE("GET /api/timing: the fraction at every frame, the knots, the ETag of the file", "[review]") {
  EditorFixture fixture;
  TimingEditor editor(fixture.file);
  const EditAnswer answer = editor.get(TimingTarget::object, "a/b#c");
  REQUIRE(answer.status == 200);
  CHECK(answer.etag == content_etag(read_file(fixture.file)));
  CHECK(answer.body["timing"].is_null());  // no key: the default, constant speed
  CHECK(answer.body["length"].get<double>() == Approx(10.0).epsilon(1e-6));
  const auto& fraction = answer.body["fraction"];
  REQUIRE(fraction.size() == 25);
  for (int k = 0; k < 25; ++k) CHECK(fraction[k].get<double>() == Approx(k / 24.0).margin(1e-6));
  // Constant speed: its two ends reproduce it.
  CHECK(answer.body["knots"] == nlohmann::json::parse("[[1, 0], [25, 1]]"));

  const EditAnswer eased = editor.get(TimingTarget::object, "eased");
  REQUIRE(eased.status == 200);
  const auto knots = eased.body["knots"];
  REQUIRE(knots.size() >= 3);
  std::vector<anim::DistanceKnot> curve;
  for (const auto& knot : knots) curve.push_back({knot[0].get<double>(), knot[1].get<double>()});
  const anim::DistanceTiming converted = anim::DistanceTiming::distance_curve(curve);
  for (double t = 1; t <= 25; t += 1.0 / 32) {  // four times finer than the conversion checks
    const double closed_form = (1 - std::cos(std::numbers::pi * (t - 1) / 24)) / 2;
    CHECK(std::abs(converted.progress(t, 1) - closed_form) <= 1e-3);
  }
  CHECK(editor.get(TimingTarget::object, "floor").status == 404);  // does not follow a path
  CHECK(editor.get(TimingTarget::object, "nobody").status == 404);
}

TEST_CASE("PUT /api/timing: only that key changes, in order, atomically, and null removes it", "[review]") {
  EditorFixture fixture;
  TimingEditor editor(fixture.file);
  const auto before = nlohmann::ordered_json::parse(read_file(fixture.file));
  const std::string knots = R"({"type": "distance-time", "knots": [[1, 0], [10, 0.2], [25, 1]]})";
  const EditAnswer answer = editor.put(TimingTarget::object, "a/b#c", knots, std::nullopt);
  REQUIRE(answer.status == 200);
  CHECK(answer.body == nlohmann::json::parse(R"({"ok": true})"));
  const std::string written = read_file(fixture.file);
  CHECK(answer.etag == content_etag(written));
  CHECK(editor.holds_own_write());
  auto after = nlohmann::ordered_json::parse(written);
  CHECK(after[timing_pointer] == nlohmann::ordered_json::parse(knots));
  auto expected = before;
  expected[timing_pointer] = nlohmann::ordered_json::parse(knots);
  CHECK(after == expected);  // ordered_json compares key order too
  CHECK(after["objects"][1].begin().key() == "shape");
  CHECK(editor.get(TimingTarget::object, "a/b#c").body["fraction"][9].get<double>() == Approx(0.2).margin(1e-9));

  REQUIRE(editor.put(TimingTarget::object, "a/b#c", "null", std::nullopt).status == 200);
  CHECK(nlohmann::ordered_json::parse(read_file(fixture.file)) == before);  // back to the original value

  write_text(fixture.file.string(), editor_scene);  // an edit in an editor: not the editor's own write
  CHECK_FALSE(editor.holds_own_write());
}

TEST_CASE("PUT /api/timing: what the loader refuses is a 400 naming the pointer, the file untouched", "[review]") {
  EditorFixture fixture;
  TimingEditor editor(fixture.file);
  const std::string original = read_file(fixture.file);
  struct Bad {
    const char* body;
    const char* expected;
  };
  const Bad bad[] = {
      {R"({"type": "distance-time", "knots": [[1, 0], [10, 0.6], [25, 0.5]]})", "/objects/1/position/timing/knots"},
      {R"({"type": "distance-time", "knots": [[1, 0], [10, 1.5], [25, 1]]})", "/objects/1/position/timing/knots"},
      {R"({"type": "wobbly"})", "/objects/1/position/timing/type"},
      {R"({"type": "ease-in-out", "ease": "constant-acceleration", "ease_in": 0.8, "ease_out": 0.5})",
       "/objects/1/position/timing"},
      {R"({"type": "constant-speed",)", "request body:1:"},
  };
  for (const Bad& b : bad) {
    INFO(b.body);
    const EditAnswer answer = editor.put(TimingTarget::object, "a/b#c", b.body, std::nullopt);
    CHECK(answer.status == 400);
    const std::string error = answer.body.value("error", "");
    CHECK(error.find(b.expected) != std::string::npos);
    CHECK(error.find('\n') == std::string::npos);
    CHECK(read_file(fixture.file) == original);
  }
  CHECK(editor.put(TimingTarget::object, "nobody", "null", std::nullopt).status == 404);
  CHECK(read_file(fixture.file) == original);
  CHECK_FALSE(editor.holds_own_write());
}

TEST_CASE("PUT with If-Match: another ETag is a 409 and changes nothing, the file's own goes ahead", "[review]") {
  EditorFixture fixture;
  TimingEditor editor(fixture.file);
  const std::string original = read_file(fixture.file);
  const std::string body = R"({"type": "ease-in-out", "ease": "sine"})";
  CHECK(editor.put(TimingTarget::object, "a/b#c", body, std::string("\"0000000000000000\"")).status == 409);
  CHECK(read_file(fixture.file) == original);
  CHECK(editor.put(TimingTarget::object, "a/b#c", body, content_etag(original)).status == 200);
}

TEST_CASE("named timings: GET gives u at every frame, PUT rewrites the curve", "[review]") {
  EditorFixture fixture;
  TimingEditor editor(fixture.file);
  const EditAnswer answer = editor.get(TimingTarget::named, "arm");
  REQUIRE(answer.status == 200);
  CHECK(answer.body["knots"] == nlohmann::json::parse("[[1, 1], [13, 5], [25, 25]]"));
  CHECK(answer.body["u"][0].get<double>() == Approx(1));
  CHECK(answer.body["u"][12].get<double>() == Approx(5));
  CHECK(answer.body["u"][24].get<double>() == Approx(25));
  const std::string linear = R"({"knots": [[1, 1], [25, 25]], "slopes": "linear"})";
  REQUIRE(editor.put(TimingTarget::named, "arm", linear, std::nullopt).status == 200);
  const EditAnswer after = editor.get(TimingTarget::named, "arm");
  for (int k = 0; k < 25; ++k) CHECK(after.body["u"][k].get<double>() == Approx(1 + k));
  CHECK(editor.get(TimingTarget::named, "leg").status == 404);
}

TEST_CASE("the edit guard: JSON only, the served Host and Origin, the loopback unless --allow-edits", "[review]") {
  const EditAccess local{"127.0.0.1", 8080, false};
  CHECK_FALSE(refuse_edit(local, "application/json", "127.0.0.1:8080", "").has_value());
  CHECK_FALSE(refuse_edit(local, "application/json; charset=utf-8", "localhost:8080", "http://127.0.0.1:8080"));
  CHECK(refuse_edit(local, "text/plain", "127.0.0.1:8080", "")->status == 415);
  CHECK(refuse_edit(local, "", "127.0.0.1:8080", "")->status == 415);
  CHECK(refuse_edit(local, "application/json", "evil.example:8080", "")->status == 403);  // DNS rebinding
  CHECK(refuse_edit(local, "application/json", "127.0.0.1:9090", "")->status == 403);
  CHECK(refuse_edit(local, "application/json", "127.0.0.1:8080", "http://evil.example")->status == 403);
  CHECK(refuse_edit(local, "application/json", "127.0.0.1:8080", "null")->status == 403);
  const EditAccess open{"0.0.0.0", 8080, false};
  CHECK_FALSE(edits_enabled(open));
  CHECK(refuse_edit(open, "application/json", "0.0.0.0:8080", "")->status == 403);
  const EditAccess allowed{"192.168.1.5", 8080, true};
  CHECK(edits_enabled(allowed));
  CHECK_FALSE(refuse_edit(allowed, "application/json", "192.168.1.5:8080", "http://192.168.1.5:8080"));
  CHECK(refuse_edit(allowed, "application/json", "localhost:8080", "")->status == 403);
}
