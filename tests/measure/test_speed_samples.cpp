// `pace speed`'s numbers against independent references: closed forms of a Hermite cubic, the
// test's own adaptive Simpson quadrature of |x'(u)|, and the pixel centroid of a rendered frame.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "pace/measure/speed_report.h"
#include "pace/measure/speed_samples.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/scene/scene_loader.h"
#include "pace/trace/renderer.h"

using namespace pace;
using namespace pace::measure;
using Catch::Matchers::Contains;

namespace {

// A scene around one object line; orthographic top view unless a camera is given.
std::string scene_text(const std::string& objects,
                       const std::string& camera =
                           R"({"projection": "orthographic", "position": [0, 10, 0],
   "look_at": [0, 0, 0], "up": [0, 0, -1], "height": 12})",
                       int frame_end = 25, int width = 320, int height = 320) {
  return fmt::format(R"({{"fps": 24, "frames": {{"start": 1, "end": {}}},
    "image": {{"width": {}, "height": {}, "samples": 16}}, "camera": {},
    "lights": [{{"type": "ambient", "color": [1, 1, 1]}}], "objects": [{}]}})",
                     frame_end, width, height, camera, objects);
}

std::vector<int> frames_between(int first, int last) {
  std::vector<int> frames;
  for (int f = first; f <= last; ++f) frames.push_back(f);
  return frames;
}

// The cubic Hermite basis on [0, 1] applied to one coordinate, and its derivative.
double hermite(double p0, double m0, double p1, double m1, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
}
double hermite_slope(double p0, double m0, double p1, double m1, double u) {
  const double u2 = u * u;
  return (6 * u2 - 6 * u) * p0 + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * p1 + (3 * u2 - 2 * u) * m1;
}

// Adaptive Simpson quadrature (Richardson-corrected), the test's own.
double simpson(const std::function<double(double)>& f, double a, double b, double fa, double fm, double fb,
               double whole, double tolerance, int depth) {
  const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6 * (fa + 4 * flm + fm), right = (b - m) / 6 * (fm + 4 * frm + fb);
  if (depth <= 0 || std::abs(left + right - whole) <= 15 * tolerance) return left + right + (left + right - whole) / 15;
  return simpson(f, a, m, fa, flm, fm, left, tolerance / 2, depth - 1) +
         simpson(f, m, b, fm, frm, fb, right, tolerance / 2, depth - 1);
}
double integrate(const std::function<double(double)>& f, double a, double b) {
  const double fa = f(a), fm = f(0.5 * (a + b)), fb = f(b);
  return simpson(f, a, b, fa, fm, fb, (b - a) / 6 * (fa + 4 * fm + fb), 1e-12, 40);
}

ObjectSpeed measure_first(const scene::Scene& scene) {
  const std::vector<std::size_t> objects = measured_objects(scene, {});
  REQUIRE(!objects.empty());
  std::vector<int> frames;
  for (int f = scene.frame_start; f <= scene.frame_end; ++f) frames.push_back(f);
  return measure_object_speed(scene, objects.front(), frames);
}

}  // namespace

TEST_CASE("constant-speed timing gives steps whose coefficient of variation is below 1e-5", "[speed]") {
  for (const char* method : {"adaptive", "chords"}) {
    INFO(method);
    const scene::Scene scene =
        scene::parse_scene(scene_text(fmt::format(R"({{"name": "ball", "shape": "sphere", "radius": 0.3,
          "position": {{"path": {{"type": "catmull-rom", "points": [[-5, 0, 0], [-4, 0, 3], [0, 0, 4], [4, 0, -4], [5, 0, 0]]}},
                       "timing": {{"type": "constant-speed"}}, "arc_length": {{"method": "{}"}}}}}})",
                                                  method)),
                           "constant.json");
    const ObjectSpeed speed = measure_first(scene);
    CHECK(speed.summary.cv < 1e-5);
    CHECK(speed.summary.max_deviation < 1e-5);
    CHECK(speed.summary.mean_step == Approx(speed.length / 24).epsilon(1e-9));
    CHECK(speed.samples.back().s == Approx(speed.length).epsilon(1e-12));
  }
}

TEST_CASE("parametric timing on a straight Hermite cubic: per-frame steps are the cubic's closed form", "[speed]") {
  // x(u) = hermite(0, 2, 10, 2, u) = -16u^3 + 24u^2 + 2u along x, increasing on [0, 1], so the arc
  // length from the start is x(u) itself; parametric timing puts u = (f - 1) / 24 at frame f.
  const scene::Scene scene = scene::parse_scene(scene_text(R"({"name": "ball", "shape": "sphere", "radius": 0.3,
      "position": {"path": {"type": "hermite", "points": [[0, 0, 0], [10, 0, 0]], "tangents": [[2, 0, 0], [2, 0, 0]]},
                   "timing": {"type": "parametric"}}})"),
                                                "straight.json");
  const ObjectSpeed speed = measure_first(scene);
  const auto x = [](double u) { return -16 * u * u * u + 24 * u * u + 2 * u; };
  REQUIRE(speed.samples.size() == 25);
  CHECK(speed.length == Approx(10).epsilon(1e-9));
  for (const SpeedSample& sample : speed.samples) {
    INFO("frame " << sample.frame);
    const double u = (sample.frame - 1) / 24.0;
    CHECK(sample.u == Approx(u).margin(1e-12));
    CHECK(sample.s == Approx(x(u)).margin(1e-7));
    CHECK(sample.position.x == Approx(x(u)).margin(1e-12));
    CHECK(sample.time == Approx((sample.frame - 1) / 24.0).margin(1e-15));
    // The last frame has no step of its own: it reports the step into it.
    const double expected = sample.frame < 25 ? x(sample.frame / 24.0) - x(u) : x(1.0) - x(23.0 / 24.0);
    CHECK(sample.speed == Approx(expected).margin(1e-7));
  }
  CHECK(speed.summary.cv > 0.2);
}

TEST_CASE("parametric timing on a curved Hermite arch: steps equal the quadrature of |x'(u)|", "[speed]") {
  // Points (0, 0, 0) and (4, 0, 0) with tangents (0, 0, 6) and (0, 0, -6): an arch in the x-z plane.
  const scene::Scene scene = scene::parse_scene(scene_text(R"({"name": "ball", "shape": "sphere", "radius": 0.3,
      "position": {"path": {"type": "hermite", "points": [[0, 0, 0], [4, 0, 0]], "tangents": [[0, 0, 6], [0, 0, -6]]},
                   "timing": {"type": "parametric"}}})"),
                                                "arch.json");
  const ObjectSpeed speed = measure_first(scene);
  const auto speed_at = [](double u) {
    return std::hypot(hermite_slope(0, 0, 4, 0, u), hermite_slope(0, 6, 0, -6, u));
  };
  CHECK(speed.length == Approx(integrate(speed_at, 0, 1)).epsilon(1e-8));
  for (std::size_t k = 0; k + 1 < speed.samples.size(); ++k) {
    INFO("frame " << speed.samples[k].frame);
    const double expected = integrate(speed_at, k / 24.0, (k + 1) / 24.0);
    CHECK(speed.samples[k].speed == Approx(expected).epsilon(1e-7));
    CHECK(speed.samples[k].position.z == Approx(hermite(0, 6, 0, -6, k / 24.0)).margin(1e-12));
  }
}

TEST_CASE("a child's steps are world distances between its successive positions", "[speed]") {
  // The parent moves along x by 0.5 per frame; the child goes along z at constant speed on its path.
  const scene::Scene scene = scene::parse_scene(
      scene_text(R"({"name": "cart", "shape": "box", "position": {"knots": [[1, [0, 0, 0]], [25, [12, 0, 0]]],
                                                                 "interpolation": "linear"}},
                    {"name": "ball", "shape": "sphere", "radius": 0.3, "parent": "cart",
                     "position": {"path": {"type": "catmull-rom", "points": [[0, 0, -3], [0, 0, 3]]},
                                  "timing": {"type": "constant-speed"}}})"),
      "child.json");
  const ObjectSpeed speed = measure_first(scene);
  CHECK(speed.has_parent);
  for (std::size_t k = 0; k + 1 < speed.samples.size(); ++k) {
    INFO("frame " << speed.samples[k].frame);
    CHECK(speed.samples[k].position.x == Approx(0.5 * k).margin(1e-9));
    CHECK(speed.samples[k].speed == Approx(std::hypot(0.5, 0.25)).epsilon(1e-9));
  }
}

TEST_CASE("steps over a frame list with gaps are per frame, and the summary is of those speeds", "[speed]") {
  const scene::Scene scene = scene::parse_scene(scene_text(R"({"name": "ball", "shape": "sphere",
      "position": {"path": {"type": "catmull-rom", "points": [[-6, 0, 0], [6, 0, 0]]}, "timing": {"type": "constant-speed"}}})"),
                                                "gaps.json");
  const ObjectSpeed speed = measure_object_speed(scene, 0, {1, 3, 9, 10});
  CHECK(speed.samples[0].step == Approx(1.0).epsilon(1e-9));  // 12 units over 24 frames: 0.5 per frame
  CHECK(speed.samples[1].step == Approx(3.0).epsilon(1e-9));
  CHECK(speed.samples[1].speed == Approx(0.5).epsilon(1e-9));
  CHECK(speed.samples[2].speed == Approx(0.5).epsilon(1e-9));
  CHECK(speed.samples[3].speed == Approx(0.5).epsilon(1e-9));  // the last: the step into it, from frame 9
  CHECK(speed.samples[3].step == 0);
  CHECK(speed.summary.cv < 1e-9);
}

TEST_CASE("summary: mean, coefficient of variation and largest deviation of the steps", "[speed]") {
  // Speeds 1, 2, 3 (the last sample has none): mean 2, population std sqrt(2/3), largest
  // deviation 1/2, first at the step from frame 10 to 11.
  std::vector<SpeedSample> samples(4);
  for (int k = 0; k < 4; ++k) {
    samples[static_cast<std::size_t>(k)].frame = 10 + k;
    samples[static_cast<std::size_t>(k)].speed = k < 3 ? k + 1.0 : 0.0;
  }
  const SpeedSummary summary = summarize_steps(samples);
  CHECK(summary.mean_step == Approx(2));
  CHECK(summary.cv == Approx(std::sqrt(2.0 / 3.0) / 2));
  CHECK(summary.max_deviation == Approx(0.5));
  CHECK(summary.max_deviation_from == 10);
  CHECK(summary.max_deviation_to == 11);
  const SpeedSummary still = summarize_steps(std::vector<SpeedSample>(3));
  CHECK(still.cv == 0);
  CHECK(still.max_deviation == 0);
}

TEST_CASE("screen positions match the pixel centroid of the rendered object within 0.5 px", "[speed][render]") {
  const std::string perspective =
      R"({"projection": "perspective", "position": [1, 6, 9], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 40})";
  const std::string orthographic =
      R"({"projection": "orthographic", "position": [0, 10, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "height": 12})";
  for (const std::string& camera : {perspective, orthographic}) {
    INFO(camera);
    const scene::Scene scene =
        scene::parse_scene(scene_text(R"({"name": "ball", "shape": "sphere", "radius": 0.25, "color": [1, 0, 0],
          "position": {"path": {"type": "catmull-rom", "points": [[-4, 0, 1], [-1, 0, -3], [2, 0, 2], [4, 0, -1]]},
                       "timing": {"type": "parametric"}}})",
                                      camera, 25, 480, 270),
                           "centroid.json");
    const ObjectSpeed speed = measure_first(scene);
    scene::ScenePrototypes prototypes = scene::build_prototypes(scene);
    trace::RenderSettings settings;
    settings.width = scene.image.width;
    settings.height = scene.image.height;
    settings.samples = scene.image.samples;
    trace::Renderer renderer(prototypes.prototypes, settings);
    for (const int frame : {1, 7, 13, 20, 25}) {
      INFO("frame " << frame);
      const image::Image image = renderer.render(scene::describe_frame(scene, prototypes, frame, 0));
      // Red under flat ambient light is the coverage of the sphere in each pixel.
      double weight = 0, x = 0, y = 0;
      for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i) {
          const double r = image.pixel(i, j).r;
          weight += r;
          x += r * (i + 0.5);
          y += r * (j + 0.5);
        }
      REQUIRE(weight > 10);
      const SpeedSample& sample = speed.samples[static_cast<std::size_t>(frame - 1)];
      REQUIRE(sample.screen);
      CHECK(std::abs(x / weight - sample.screen->x) < 0.5);
      CHECK(std::abs(y / weight - sample.screen->y) < 0.5);
    }
  }
}

TEST_CASE("measured objects: all of them, or those named, unknown or still names are errors", "[speed][errors]") {
  const scene::Scene scene = scene::parse_scene(scene_text(R"({"name": "box", "shape": "box"},
                    {"name": "ball", "shape": "sphere",
                     "position": {"path": {"type": "catmull-rom", "points": [[-6, 0, 0], [6, 0, 0]]}}})"),
                                                "names.json");
  CHECK(measured_objects(scene, {}) == std::vector<std::size_t>{1});
  CHECK(measured_objects(scene, {"ball", "ball"}) == std::vector<std::size_t>{1});
  CHECK_THROWS_WITH(measured_objects(scene, {"bal"}), Contains("--object \"bal\": no object of that name"));
  CHECK_THROWS_WITH(measured_objects(scene, {"box"}),
                    Contains("--object \"box\": it neither follows a path nor is animated"));
  const scene::Scene still = scene::parse_scene(scene_text(R"({"name": "box", "shape": "box"})"), "still.json");
  CHECK_THROWS_WITH(measured_objects(still, {}), Contains("still.json: no object follows a path or is animated"));
  CHECK_THROWS_WITH(timing_for_mode("linear", scene), Contains("--compare-timing \"linear\""));
}

TEST_CASE("JSON output has the documented shape", "[speed][json]") {
  const scene::Scene scene = scene::parse_scene(scene_text(R"({"name": "ball", "shape": "sphere",
      "position": {"path": {"type": "catmull-rom", "points": [[-6, 0, 0], [6, 0, 0]]}}})"),
                                                "shape.json");
  const nlohmann::json json = speed_json("shape.json", {measure_object_speed(scene, 0, frames_between(1, 3))});
  CHECK(json["scene"] == "shape.json");
  const nlohmann::json& ball = json["objects"][0];
  CHECK(ball["name"] == "ball");
  CHECK(ball["length"].get<double>() == Approx(12));
  REQUIRE(ball["frames"].size() == 3);
  const nlohmann::json& first = ball["frames"][0];
  for (const char* key : {"frame", "time", "u", "s", "position", "speed", "screen"}) CHECK(first.contains(key));
  CHECK(first["position"][0].get<double>() == Approx(-6));
  CHECK(first["screen"][0].get<double>() == Approx(0.0).margin(1e-9));  // x = -6 is the left edge of a 12-wide view
  CHECK(first["screen"][1].get<double>() == Approx(160));
  for (const char* key : {"mean_step", "cv", "max_deviation"}) CHECK(ball["summary"].contains(key));
}

TEST_CASE("timing names are one vocabulary: the scene's words come back in the JSON and --compare-timing takes them",
          "[speed][json]") {
  // The scene's "type" (or, for "ease-in-out", its "ease") is the word the output names.
  const struct {
    const char* timing;
    const char* name;
  } rows[] = {
      {R"({"type": "constant-speed"})", "constant-speed"},
      {R"({"type": "ease-in-out"})", "sine"},
      {R"({"type": "ease-in-out", "ease": "sine"})", "sine"},
      {R"({"type": "ease-in-out", "ease": "constant-acceleration"})", "constant-acceleration"},
      {R"({"type": "distance-time", "knots": [[1, 0], [25, 1]]})", "distance-time"},
      {R"({"type": "parametric"})", "parametric"},
  };
  for (const auto& row : rows) {
    INFO(row.timing);
    const scene::Scene scene = scene::parse_scene(
        scene_text(fmt::format(R"({{"name": "ball", "shape": "sphere", "position": {{"path": {{"type": "catmull-rom",
            "points": [[-6, 0, 0], [0, 0, 2], [6, 0, 0]]}}, "timing": {}}}}})",
                               row.timing)),
        "names.json");
    const ObjectSpeed measured = measure_object_speed(scene, 0, frames_between(1, 3));
    CHECK(speed_json("names.json", {measured})["objects"][0]["timing"] == row.name);
    if (std::string(row.name) != "distance-time") {
      CHECK(measure_object_speed(scene, 0, frames_between(1, 3), timing_for_mode(row.name, scene)).timing == row.name);
    }
  }
  CHECK(comparable_timing_names() == "constant-speed, sine, constant-acceleration, parametric");
  const scene::Scene scene = scene::parse_scene(scene_text(R"({"name": "ball", "shape": "sphere",
      "position": {"path": {"type": "catmull-rom", "points": [[-6, 0, 0], [6, 0, 0]]}}})"),
                                                "names.json");
  for (const char* other : {"distance-time", "acceleration", "sine-ease"})
    CHECK_THROWS_WITH(timing_for_mode(other, scene), Contains("expected one of constant-speed, sine"));
}
