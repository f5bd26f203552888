// `pace speed`'s pictures, `pace sheet` and `pace gif`: the files exist with the expected size and
// frame count, are not blank, and show the right colours where the numbers say they should.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include "documented_limits.h"
#include "pace/cli/app.h"
#include "pace/cli/command.h"
#include "pace/image/image_output.h"
#include "pace/measure/speed_samples.h"
#include "pace/pictures/picture_limits.h"
#include "pace/pictures/plot_speed.h"
#include "pace/pictures/strobe_image.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/scene/scene_loader.h"
#include "scratch_directory.h"

using namespace pace;
using namespace pace::pictures;
using namespace pace::measure;
using namespace pace::cli;

namespace {

const std::string scenes_dir = PACE_SOURCE_DIR "/scenes/";

using test::ScratchDirectory;

// The exit code of `pace SUBCOMMAND ARGUMENTS...`, through the whole command line in process.
int run_pace(const std::string& subcommand, std::vector<std::string> arguments) {
  arguments.insert(arguments.begin(), subcommand);
  return run_command_line(arguments);
}

// An image file read back as 8-bit-derived floats, with its size.
struct Picture {
  int width = 0, height = 0;
  OIIO::ImageBuf buffer;
  explicit Picture(const std::string& path, int subimage = 0) : buffer(path, subimage, 0) {
    REQUIRE(buffer.read(subimage, 0, true, OIIO::TypeFloat));
    width = buffer.spec().width;
    height = buffer.spec().height;
  }
  glm::vec3 at(int x, int y) const {
    std::array<float, 4> value{};
    buffer.getpixel(x, y, value.data(), 4);
    return {value[0], value[1], value[2]};
  }
  // How many distinct 8-bit colours the picture has (a blank one has 1).
  std::size_t colour_count() const {
    std::vector<int> seen;
    for (int y = 0; y < height; y += 2)
      for (int x = 0; x < width; x += 2) {
        const glm::ivec3 c = glm::ivec3(at(x, y) * 255.0f + 0.5f);
        const int key = (c.r << 16) | (c.g << 8) | c.b;
        if (std::find(seen.begin(), seen.end(), key) == seen.end()) seen.push_back(key);
        if (seen.size() > 50) return seen.size();
      }
    return seen.size();
  }
};

// The sRGB encoding of IEC 61966-2-1, written out here rather than taken from pace's srgb.h.
float iec_srgb(float linear) {
  return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}
glm::vec3 iec_srgb(glm::vec3 linear) { return {iec_srgb(linear.r), iec_srgb(linear.g), iec_srgb(linear.b)}; }

// Where an orthographic camera looking straight down (-y) with up = (0, 0, -1) puts a world point
// in a width x height image showing view_height units: x to the right, z down the picture.
glm::dvec2 top_view_pixel(glm::dvec3 world, int width, int height, double view_height) {
  const double pixels_per_unit = height / view_height;
  return {width / 2.0 + world.x * pixels_per_unit, height / 2.0 + world.z * pixels_per_unit};
}

bool close_to(glm::vec3 a, glm::vec3 b, float tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance && std::abs(a.b - b.b) <= tolerance;
}

// Whether the disc of 0.7 `radius_px` around `centre` is mostly `expected` (the path line and a
// tick cross an exposure's centre; the rest is the object) and centred on it within 1.5 px.
bool disc_shows(const Picture& picture, glm::dvec2 centre, double radius_px, glm::vec3 expected) {
  int inside = 0, matching = 0;
  glm::dvec2 matched_sum{0};
  for (int y = static_cast<int>(centre.y - radius_px); y <= static_cast<int>(centre.y + radius_px); ++y)
    for (int x = static_cast<int>(centre.x - radius_px); x <= static_cast<int>(centre.x + radius_px); ++x) {
      if (x < 0 || y < 0 || x >= picture.width || y >= picture.height) continue;
      if (glm::distance(glm::dvec2(x + 0.5, y + 0.5), centre) > 0.7 * radius_px) continue;
      ++inside;
      if (close_to(picture.at(x, y), expected, 3.0f / 255)) {
        ++matching;
        matched_sum += glm::dvec2(x + 0.5, y + 0.5);
      }
    }
  UNSCOPED_INFO("inside " << inside << ", matching " << matching);
  return inside > 20 && matching > inside * 4 / 10 &&
         glm::distance(matched_sum / static_cast<double>(matching), centre) < 1.5;
}

std::vector<ObjectSpeed> measure_scene(const scene::Scene& scene) {
  std::vector<int> frames;
  for (int f = scene.frame_start; f <= scene.frame_end; ++f) frames.push_back(f);
  std::vector<ObjectSpeed> objects;
  for (const std::size_t index : measured_objects(scene, {}))
    objects.push_back(measure_object_speed(scene, index, frames));
  return objects;
}

}  // namespace

TEST_CASE("speed graph: each series drawn at hand-computed pixels, speed up and frames right", "[speed][plot]") {
  ScratchDirectory scratch;
  // An explicit layout: 900 x 500 with margins left 80, right 24, top 48, bottom 60, so the plotting
  // area spans x 80..876 (796 px) for frames 0..10 and y 440..48 (392 px) for speeds 0..2:
  // frame f at x = 80 + 79.6 f, speed v at y = 48 + 196 (2 - v).
  PlotLayout layout;
  layout.x_min = 0, layout.x_max = 10, layout.y_min = 0, layout.y_max = 2;
  REQUIRE((layout.width == 900 && layout.height == 500 && layout.left == 80 && layout.right == 24 && layout.top == 48 &&
           layout.bottom == 60));
  PlotSeries rising{"rising", {0.8f, 0.1f, 0.1f}, false, {}};
  for (int k = 0; k <= 10; ++k) rising.points.push_back({k, 0.1 + 0.14 * k});  // 0.1 .. 1.5
  const PlotSeries flat{"flat", {0.1f, 0.3f, 0.9f}, true, {{0, 0.5}, {10, 0.5}}};
  const std::string path = scratch.file("plot.png");
  draw_speed_plot({rising, flat}, layout, "hand-made").write(path);

  const Picture picture(path);
  REQUIRE(picture.width == 900);
  REQUIRE(picture.height == 500);
  for (int k = 0; k <= 10; ++k) {
    const double speed = 0.1 + 0.14 * k;
    INFO("frame " << k << ", speed " << speed);
    const int x = static_cast<int>(80 + 79.6 * k);
    CHECK(close_to(picture.at(x, static_cast<int>(48 + 196 * (2 - speed))), rising.color, 2.5f / 255));
    // A flipped axis would have put the point here instead: nothing of the series is there.
    if (std::abs(speed - 1) > 0.05) {
      CHECK_FALSE(close_to(picture.at(x, static_cast<int>(48 + 196 * speed)), rising.color, 0.1f));
    }
    if (k != 5) {  // the middle frame is its own mirror
      CHECK_FALSE(close_to(picture.at(static_cast<int>(80 + 79.6 * (10 - k)), static_cast<int>(48 + 196 * (2 - speed))),
                           rising.color, 0.1f));
    }
  }
  // The dashed series: along its row (speed 0.5, y = 342), dashes and gaps.
  int dash = 0, gap = 0;
  for (int x = 90; x < 866; ++x) (close_to(picture.at(x, 342), flat.color, 0.1f) ? dash : gap) += 1;
  CHECK(dash > 300);
  CHECK(gap > 150);
}

TEST_CASE("speed graph layout: frames end to end, speeds from 0 to a round number above the fastest", "[speed][plot]") {
  PlotSeries rising{"rising", {0.8f, 0.1f, 0.1f}, false, {}};
  for (int k = 0; k <= 10; ++k) rising.points.push_back({3 + k, 0.1 + 0.14 * k});  // frames 3..13, up to 1.5
  const PlotLayout layout = plot_layout({rising}, 640, 360);
  CHECK(layout.width == 640);
  CHECK(layout.height == 360);
  CHECK(layout.x_min == 3);
  CHECK(layout.x_max == 13);
  CHECK(layout.y_min == 0);
  // 8 % headroom over 1.5 is 1.62; ticks about a fifth of that apart round to 0.2; the next tick is 1.8.
  CHECK(layout.y_max == Approx(1.8));

  // Measured series: one per object and per compared object, the compared one dashed, every frame.
  const scene::Scene scene = scene::load_scene(scenes_dir + "side_by_side.json");
  const std::vector<ObjectSpeed> objects = measure_scene(scene);
  const std::vector<ObjectSpeed> compared = {
      measure_object_speed(scene, objects[0].object, {1, 2, 3, 4, 5}, timing_for_mode("constant-speed", scene))};
  const std::vector<PlotSeries> series = speed_series(objects, compared);
  REQUIRE(series.size() == 3);
  CHECK_FALSE(series[0].dashed);
  CHECK(series[2].dashed);
  CHECK(series[0].label == "parametric (parametric)");
  CHECK(series[2].label == "parametric (constant-speed)");
  CHECK(series[0].points.size() == 48);
  CHECK(series[0].points.back() == glm::dvec2(48, objects[0].samples.back().speed));
  const PlotLayout measured = plot_layout(series, 900, 500);
  CHECK(measured.x_min == 1);
  CHECK(measured.x_max == 48);
}

TEST_CASE("nice ticks are round numbers covering the range", "[speed][plot]") {
  CHECK(nice_ticks(0, 1, 5) == std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1});
  CHECK(nice_ticks(1, 48, 10) == std::vector<double>{5, 10, 15, 20, 25, 30, 35, 40, 45});
  CHECK(nice_ticks(1, 1, 5).empty());
}

TEST_CASE("strobe image: the scene's size, each strobed frame shows the object at its screen position",
          "[speed][strobe][render]") {
  ScratchDirectory scratch;
  const scene::Scene scene = scene::load_scene(scenes_dir + "side_by_side.json");
  const std::vector<ObjectSpeed> objects = measure_scene(scene);
  const int every = 6;
  const std::string path = scratch.file("strobe.png");
  render_strobe(scene, objects, every).write(path);

  const Picture picture(path);
  REQUIRE(picture.width == scene.image.width);
  REQUIRE(picture.height == scene.image.height);
  CHECK(picture.colour_count() > 10);
  // scenes/side_by_side.json: 640 x 360, orthographic from +y, up (0, 0, -1), 11 units high.
  REQUIRE((scene.image.width == 640 && scene.image.height == 360));
  const double radius_px = 0.3 * 360 / 11.0;  // sphere radius 0.3
  std::vector<int> frames;
  for (int f = scene.frame_start; f <= scene.frame_end; ++f) frames.push_back(f);
  const std::vector<int> exposures = strobed_frames(frames, every);
  CHECK(exposures == std::vector<int>{1, 7, 13, 19, 25, 31, 37, 43});
  for (const ObjectSpeed& object : objects) {
    // Flat ambient light: the rendered sphere is exactly its albedo, sRGB-encoded.
    const glm::vec3 expected = iec_srgb(glm::vec3(object.color));
    for (const int frame : exposures) {
      INFO(object.name << " frame " << frame);
      const SpeedSample& sample = object.samples[static_cast<std::size_t>(frame - 1)];
      const glm::dvec2 centre = top_view_pixel(sample.position, 640, 360, 11);
      REQUIRE(sample.screen);
      CHECK(sample.screen->x == Approx(centre.x).margin(1e-9));
      CHECK(sample.screen->y == Approx(centre.y).margin(1e-9));
      CHECK(disc_shows(picture, centre, radius_px, expected));
    }
  }
}

TEST_CASE("strobe image: children of a strobed object are strobed with it", "[speed][strobe][render]") {
  ScratchDirectory scratch;
  const scene::Scene scene = scene::parse_scene(R"({"frames": {"start": 1, "end": 13},
    "image": {"width": 320, "height": 240, "samples": 4},
    "camera": {"projection": "orthographic", "position": [0, 10, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "height": 8},
    "lights": [{"type": "ambient", "color": [1, 1, 1]}],
    "objects": [
      {"name": "carrier", "shape": "sphere", "radius": 0.3, "color": [1, 0, 0],
       "position": {"path": {"type": "catmull-rom", "points": [[-4, 0, -1], [4, 0, -1]]}}},
      {"name": "rider", "shape": "sphere", "radius": 0.3, "color": [0, 1, 0], "parent": "carrier", "position": [0, 0, 2]}]})",
                                                "children.json");
  const std::vector<ObjectSpeed> objects = measure_scene(scene);
  REQUIRE(objects.size() == 1);
  const std::string path = scratch.file("strobe.png");
  render_strobe(scene, objects, 4).write(path);
  const Picture picture(path);
  const double radius_px = 0.3 * 240 / 8.0;
  for (const int frame : {1, 5, 9, 13}) {
    INFO("frame " << frame);
    // The carrier runs along x = -4 .. 4 at z = -1 at constant speed over frames 1..13.
    const glm::dvec3 carrier{-4 + 8 * (frame - 1) / 12.0, 0, -1};
    CHECK(disc_shows(picture, top_view_pixel(carrier, 320, 240, 8), radius_px, {1, 0, 0}));
    CHECK(disc_shows(picture, top_view_pixel(carrier + glm::dvec3(0, 0, 2), 320, 240, 8), radius_px, {0, 1, 0}));
  }
}

TEST_CASE("tick colours: the ramp's middle at the mean speed, its ends at ±50%", "[speed][strobe]") {
  CHECK(relative_speed_color(2, 2) == speed_ramp(0.5));
  CHECK(relative_speed_color(1, 2) == speed_ramp(0));
  CHECK(relative_speed_color(3.5, 2) == speed_ramp(1));
  CHECK(relative_speed_color(1, 0) == speed_ramp(0.5));
}

TEST_CASE("pace speed --check-uniform: 1 on the parametric side, 0 on the constant-speed one", "[speed][command]") {
  const std::string side_by_side = scenes_dir + "side_by_side.json";
  CHECK(run_pace("speed", {side_by_side, "--check-uniform", "0.01", "--object", "parametric", "--csv"}) ==
        exit_failure);
  CHECK(run_pace("speed", {side_by_side, "--check-uniform", "0.01", "--object", "constant_speed", "--csv"}) == exit_ok);
  CHECK(run_pace("speed", {side_by_side, "--check-uniform", "0.01", "--csv"}) == exit_failure);
  CHECK(run_pace("speed", {scenes_dir + "ball_constant_speed.json", "--check-uniform", "1e-5", "--csv"}) == exit_ok);
  CHECK(run_pace("speed", {side_by_side, "--object", "nobody"}) == exit_bad_input);
  CHECK(run_pace("speed", {side_by_side, "--frames", "9-3"}) == exit_bad_input);
  CHECK(run_pace("speed", {side_by_side, "--compare-timing", "sine"}) == exit_bad_input);
}

TEST_CASE("pace speed --plot and --strobe write pictures of the expected sizes", "[speed][command][render]") {
  ScratchDirectory scratch;
  const std::string plot = scratch.file("graphs/plot.png"), strobe = scratch.file("strobe.png");
  REQUIRE(run_pace("speed", {scenes_dir + "ease_in_out.json", "--csv", "--plot", plot, "--compare-timing", "parametric",
                             "--plot-width", "640", "--plot-height", "360", "--strobe", strobe, "--strobe-every",
                             "8"}) == exit_ok);
  const Picture graph(plot), image(strobe);
  CHECK(graph.width == 640);
  CHECK(graph.height == 360);
  CHECK(image.width == 640);
  CHECK(image.height == 360);
  CHECK(graph.colour_count() > 10);
  CHECK(image.colour_count() > 10);
}

TEST_CASE("pace speed --plot titles the graph with the scene's file name, inside the picture", "[speed][command]") {
  ScratchDirectory scratch;
  // A deep directory: its full path would be far wider than the 900-pixel graph.
  const std::filesystem::path deep = scratch.path() / std::string(120, 'd') / std::string(120, 'e');
  std::filesystem::create_directories(deep);
  std::filesystem::copy_file(scenes_dir + "side_by_side.json", deep / "side_by_side.json");
  const std::string plot = scratch.file("plot.png");
  REQUIRE(run_pace("speed", {(deep / "side_by_side.json").string(), "--csv", "--plot", plot}) == exit_ok);
  const Picture graph(plot);
  REQUIRE(graph.width == 900);
  // The title's glyphs (16 px, baseline at y = 22) fill rows 8-20 and nothing else does. Its
  // 39 characters take about 330 px, centred on the plotting area (x = 478): the outer 100 px on
  // each side stay white, the middle does not.
  int inked_middle = 0, inked_edges = 0;
  for (int y = 8; y <= 20; ++y)
    for (int x = 0; x < graph.width; ++x) {
      if (close_to(graph.at(x, y), {1, 1, 1}, 0.02f)) continue;
      if (x < 100 || x >= graph.width - 100) ++inked_edges;
      if (x >= 400 && x < 560) ++inked_middle;
    }
  CHECK(inked_edges == 0);
  CHECK(inked_middle > 50);
}

namespace {

// Frames 1..count of a w x h sequence, frame f a flat grey-ish colour of its own (linear).
glm::vec3 frame_colour(int frame) { return {0.1f * frame, 0.5f, 1.0f - 0.1f * frame}; }

void write_sequence(const std::string& pattern, int count, int width, int height) {
  for (int f = 1; f <= count; ++f) {
    image::Image image = image::make_image(width, height);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) image.set_pixel(x, y, frame_colour(f));
    image::write_image(image, fmt::format(fmt::runtime(pattern), f), image::OutputMetadata{});
  }
}

}  // namespace

TEST_CASE("pace sheet: a grid of every frame on disk, each cell showing its frame", "[sheet][command]") {
  ScratchDirectory scratch;
  write_sequence(scratch.file("f.{:04d}.exr"), 7, 40, 30);
  const std::string sheet = scratch.file("sheet.png");
  REQUIRE(run_pace("sheet", {scratch.file("f.####.exr"), "-o", sheet, "--columns", "3"}) == exit_ok);
  const Picture picture(sheet);
  constexpr int gap = 4;
  CHECK(picture.width == gap + 3 * (40 + gap));
  CHECK(picture.height == gap + 3 * (30 + gap));
  for (int f = 1; f <= 7; ++f) {
    INFO("frame " << f);
    const int x = gap + ((f - 1) % 3) * (40 + gap), y = gap + ((f - 1) / 3) * (30 + gap);
    // The bottom-right corner of the cell: clear of the frame-number label.
    CHECK(close_to(picture.at(x + 36, y + 26), iec_srgb(frame_colour(f)), 1.5f / 255));
  }
  // --frames picks some; --cell-width scales them.
  REQUIRE(run_pace("sheet", {scratch.file("f.####.exr"), "-o", sheet, "--frames", "2-6x2", "--cell-width", "80"}) ==
          exit_ok);
  const Picture picked(sheet);
  CHECK(picked.width == gap + 2 * (80 + gap));
  CHECK(picked.height == gap + 2 * (60 + gap));
  CHECK(close_to(picked.at(gap + 80 + gap + 70, gap + 50), iec_srgb(frame_colour(4)), 1.5f / 255));
  CHECK(run_pace("sheet", {scratch.file("g.####.exr"), "-o", sheet}) == exit_bad_input);
  CHECK(run_pace("sheet", {scratch.file("f.####.exr"), "-o", sheet, "--frames", "1-9"}) == exit_bad_input);
}

TEST_CASE("pace gif: one subimage per frame, the frames' size and colours, the rate asked for", "[gif][command]") {
  ScratchDirectory scratch;
  write_sequence(scratch.file("f.{:04d}.png"), 5, 48, 32);
  const std::string gif = scratch.file("preview.gif");
  REQUIRE(run_pace("gif", {scratch.file("f.####.png"), "-o", gif, "--fps", "10"}) == exit_ok);
  auto in = OIIO::ImageInput::open(gif);
  REQUIRE(in);
  int subimages = 0;
  while (in->seek_subimage(subimages, 0)) ++subimages;
  CHECK(subimages == 5);
  CHECK(in->spec(0).width == 48);
  CHECK(in->spec(0).height == 32);
  CHECK(in->spec(0).get_float_attribute("FramesPerSecond", 0) == Approx(10));
  in->close();
  for (int f = 1; f <= 5; ++f) {
    INFO("frame " << f);
    const Picture frame(gif, f - 1);
    // GIF's palette is 8-bit per channel; a flat frame keeps its colour up to quantisation.
    CHECK(close_to(frame.at(24, 16), iec_srgb(frame_colour(f)), 6.0f / 255));
  }
  CHECK(run_pace("gif", {scratch.file("f.####.png"), "-o", gif, "--fps", "0"}) == exit_bad_input);
  // A frame of another size is bad input, found while writing: no partial GIF is left.
  image::write_image(image::make_image(20, 20), scratch.file("f.0006.png"), image::OutputMetadata{});
  const std::string partial = scratch.file("partial.gif");
  CHECK(run_pace("gif", {scratch.file("f.####.png"), "-o", partial}) == exit_bad_input);
  CHECK_FALSE(std::filesystem::exists(partial));
  CHECK(std::distance(std::filesystem::directory_iterator(scratch.file("")), {}) == 7);  // 6 frames, preview.gif
}

TEST_CASE("docs/speed.md's limits are the code's, and the options obey them", "[speed][limits][docs]") {
  const std::map<std::string, double> code = {
      {"min_plot_width", min_plot_width},
      {"min_plot_height", min_plot_height},
      {"max_plot_side", max_plot_side},
      {"min_sheet_cell_width", min_sheet_cell_width},
      {"max_sheet_cell_width", max_sheet_cell_width},
      {"max_gif_fps", max_gif_fps},
  };
  CHECK(test::documented_limits(PACE_SOURCE_DIR "/docs/speed.md") == code);
  const std::string scene = scenes_dir + "side_by_side.json";
  CHECK(run_pace("speed", {scene, "--plot", "p.png", "--plot-width", std::to_string(min_plot_width - 1)}) ==
        exit_bad_input);
  CHECK(run_pace("speed", {scene, "--plot", "p.png", "--plot-height", std::to_string(max_plot_side + 1)}) ==
        exit_bad_input);
  CHECK(run_pace("sheet", {"f.####.png", "-o", "s.png", "--cell-width", std::to_string(min_sheet_cell_width - 1)}) ==
        exit_bad_input);
  CHECK(run_pace("gif", {"f.####.png", "-o", "g.gif", "--fps", fmt::format("{}", max_gif_fps * 1.01)}) ==
        exit_bad_input);
  CHECK_FALSE(std::filesystem::exists("p.png"));
}
