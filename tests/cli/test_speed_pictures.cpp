// `pace speed`'s pictures, `pace sheet` and `pace gif`: the files exist with the expected size and
// frame count, are not blank, and show the right colours where the numbers say they should.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include "pace/cli/app.h"
#include "pace/cli/command.h"
#include "pace/cli/plot_speed.h"
#include "pace/cli/speed_samples.h"
#include "pace/cli/strobe_image.h"
#include "pace/image/image_output.h"
#include "pace/image/srgb.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/scene/scene_loader.h"
#include "pace/trace/camera.h"
#include "scratch_directory.h"

using namespace pace;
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

std::vector<ObjectSpeed> measure_scene(const render::Scene& scene) {
  std::vector<int> frames;
  for (int f = scene.frame_start; f <= scene.frame_end; ++f) frames.push_back(f);
  std::vector<ObjectSpeed> objects;
  for (const std::size_t index : path_objects(scene, {})) objects.push_back(measure_object_speed(scene, index, frames));
  return objects;
}

}  // namespace

TEST_CASE("speed graph: expected size, not blank, each series' colour at its data points", "[speed][plot]") {
  ScratchDirectory scratch;
  const render::Scene scene = render::load_scene(scenes_dir + "side_by_side.json");
  const std::vector<ObjectSpeed> objects = measure_scene(scene);
  const std::vector<ObjectSpeed> compared = {
      measure_object_speed(scene, objects[0].object, {1, 2, 3, 4, 5}, timing_for_mode("constant-speed", scene))};
  const std::vector<PlotSeries> series = speed_series(objects, compared);
  REQUIRE(series.size() == 3);
  CHECK(series[2].dashed);
  const PlotLayout layout = plot_layout(series, 900, 500);
  CHECK(layout.y_min == 0);
  const std::string path = scratch.file("plot.png");
  draw_speed_plot(series, layout, "side by side").write(path);

  const Picture picture(path);
  CHECK(picture.width == 900);
  CHECK(picture.height == 500);
  CHECK(picture.colour_count() > 10);
  for (std::size_t i = 0; i < 2; ++i) {
    INFO(series[i].label);
    int matching = 0;
    for (const glm::dvec2 point : series[i].points) {
      const glm::dvec2 pixel = layout.to_pixel(point);
      REQUIRE(pixel.x >= layout.left - 1);
      REQUIRE(pixel.x <= layout.width - layout.right + 1);
      if (close_to(picture.at(static_cast<int>(pixel.x), static_cast<int>(pixel.y)), series[i].color, 2.5f / 255))
        ++matching;
    }
    // Where the two curves cross, the later one is on top.
    CHECK(matching >= static_cast<int>(series[i].points.size()) * 8 / 10);
  }
}

TEST_CASE("nice ticks are round numbers covering the range", "[speed][plot]") {
  CHECK(nice_ticks(0, 1, 5) == std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1});
  CHECK(nice_ticks(1, 48, 10) == std::vector<double>{5, 10, 15, 20, 25, 30, 35, 40, 45});
  CHECK(nice_ticks(1, 1, 5).empty());
}

TEST_CASE("strobe image: the scene's size, each strobed frame shows the object at its screen position",
          "[speed][strobe][render]") {
  ScratchDirectory scratch;
  const render::Scene scene = render::load_scene(scenes_dir + "side_by_side.json");
  const std::vector<ObjectSpeed> objects = measure_scene(scene);
  const int every = 6;
  const std::string path = scratch.file("strobe.png");
  render_strobe(scene, objects, every).write(path);

  const Picture picture(path);
  REQUIRE(picture.width == scene.image.width);
  REQUIRE(picture.height == scene.image.height);
  CHECK(picture.colour_count() > 10);
  const render::Camera camera(render::camera_pose(scene, scene.frame_start), scene.image.width, scene.image.height);
  const double radius_px = 0.3 * scene.image.height / 11.0;  // sphere radius 0.3 in an 11-unit-high view
  std::vector<int> frames;
  for (int f = scene.frame_start; f <= scene.frame_end; ++f) frames.push_back(f);
  const std::vector<int> exposures = strobed_frames(frames, every);
  CHECK(exposures == std::vector<int>{1, 7, 13, 19, 25, 31, 37, 43});
  for (const ObjectSpeed& object : objects) {
    // Flat ambient light: the rendered sphere is exactly its albedo, sRGB-encoded.
    const glm::vec3 expected = render::encode_srgb(glm::vec3(object.color));
    for (const int frame : exposures) {
      INFO(object.name << " frame " << frame);
      const auto centre = camera.project(object.samples[static_cast<std::size_t>(frame - 1)].position);
      REQUIRE(centre);
      CHECK(*centre == glm::dvec2(object.samples[static_cast<std::size_t>(frame - 1)].screen.value()));
      CHECK(disc_shows(picture, *centre, radius_px, expected));
    }
  }
}

TEST_CASE("strobe image: children of a strobed object are strobed with it", "[speed][strobe][render]") {
  ScratchDirectory scratch;
  const render::Scene scene = render::parse_scene(R"({"frames": {"start": 1, "end": 13},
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
  const render::Camera camera(render::camera_pose(scene, 1), scene.image.width, scene.image.height);
  const double radius_px = 0.3 * scene.image.height / 8.0;
  for (const int frame : {1, 5, 9, 13}) {
    INFO("frame " << frame);
    const glm::dvec3 carrier = objects[0].samples[static_cast<std::size_t>(frame - 1)].position;
    CHECK(disc_shows(picture, camera.project(carrier).value(), radius_px, {1, 0, 0}));
    CHECK(disc_shows(picture, camera.project(carrier + glm::dvec3(0, 0, 2)).value(), radius_px, {0, 1, 0}));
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
    render::Image image = render::make_image(width, height);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) image.set_pixel(x, y, frame_colour(f));
    render::write_image(image, fmt::format(fmt::runtime(pattern), f), render::OutputMetadata{});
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
    CHECK(close_to(picture.at(x + 36, y + 26), render::encode_srgb(frame_colour(f)), 1.5f / 255));
  }
  // --frames picks some; --cell-width scales them.
  REQUIRE(run_pace("sheet", {scratch.file("f.####.exr"), "-o", sheet, "--frames", "2-6x2", "--cell-width", "80"}) ==
          exit_ok);
  const Picture picked(sheet);
  CHECK(picked.width == gap + 2 * (80 + gap));
  CHECK(picked.height == gap + 2 * (60 + gap));
  CHECK(close_to(picked.at(gap + 80 + gap + 70, gap + 50), render::encode_srgb(frame_colour(4)), 1.5f / 255));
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
    CHECK(close_to(frame.at(24, 16), render::encode_srgb(frame_colour(f)), 6.0f / 255));
  }
  CHECK(run_pace("gif", {scratch.file("f.####.png"), "-o", gif, "--fps", "0"}) == exit_bad_input);
  // A frame of another size is bad input, found while writing: no partial GIF is left.
  render::write_image(render::make_image(20, 20), scratch.file("f.0006.png"), render::OutputMetadata{});
  const std::string partial = scratch.file("partial.gif");
  CHECK(run_pace("gif", {scratch.file("f.####.png"), "-o", partial}) == exit_bad_input);
  CHECK_FALSE(std::filesystem::exists(partial));
  CHECK(std::distance(std::filesystem::directory_iterator(scratch.file("")), {}) == 7);  // 6 frames, preview.gif
}
