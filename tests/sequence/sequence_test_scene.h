#pragma once
// The scene the sequence tests render, whose every pixel is known by hand, and a reader of frame
// files through OpenImageIO directly (not pace's read_image), so the expected values never come
// from the code under test.
//
// 64 x 64 pixels, orthographic, looking down -y from above with up = -z: 8 pixels per scene unit,
// pixel column 32 + 8x, row 32 + 8z, one sample at each pixel centre. A ball of radius 0.375 lit by
// a white ambient light alone is its colour, flat; elsewhere the background shows, with alpha 0.
// It moves on a straight two-point path with parametric timing over frames 1-8: x = frame - 4.5.

#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <glm/glm.hpp>

#include "pace/scene/scene.h"
#include "pace/scene/scene_loader.h"
#include "pace/sequence/sequence_render.h"

namespace pace::test {

inline constexpr int sequence_first_frame = 1;
inline constexpr int sequence_last_frame = 8;
inline constexpr int sequence_image_size = 64;                             // pixels, square
inline constexpr glm::vec4 sequence_background{0.25f, 0.5f, 0.75f, 0.0f};  // exact in half float
inline constexpr glm::vec4 sequence_ball{0.5f, 0.25f, 1.0f, 1.0f};

inline scene::Scene sequence_test_scene() {
  return scene::parse_scene(R"({
    "fps": 24,
    "frames": {"start": 1, "end": 8},
    "image": {"width": 64, "height": 64, "samples": 1},
    "background": [0.25, 0.5, 0.75],
    "camera": {"projection": "orthographic", "position": [0, 10, 0], "look_at": [0, 0, 0], "up": [0, 0, -1],
               "height": 8},
    "lights": [{"type": "ambient", "color": [1, 1, 1]}],
    "objects": [{"name": "ball", "shape": "sphere", "radius": 0.375, "color": [0.5, 0.25, 1],
                 "position": {"path": {"type": "catmull-rom", "points": [[-3.5, 0, 0], [3.5, 0, 0]]},
                              "timing": {"type": "parametric"}}}]
  })",
                            "sequence_test_scene.json");
}

inline std::vector<int> all_sequence_frames() {
  std::vector<int> frames;
  for (int frame = sequence_first_frame; frame <= sequence_last_frame; ++frame) frames.push_back(frame);
  return frames;
}

// The pixel that holds the ball's centre at `frame`: x = frame - 4.5 is column 32 + 8x = 8 frame - 4
// (its pixel centre 1/16 unit off the ball's); row 32. The ball of any other frame is 1 unit away.
inline int ball_column(int frame) { return 8 * frame - 4; }
inline constexpr int ball_row = 32;

// "<directory>/ball.0003.exr": the file name written out here by hand, not by pace's patterns.
inline std::string sequence_pattern(const std::filesystem::path& directory) {
  return (directory / "ball.####.exr").string();
}
inline std::string sequence_frame_file(const std::filesystem::path& directory, int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "ball.%04d.exr", frame);
  return (directory / name).string();
}

// Every frame of the scene into `directory`, at the scene's size, on `threads` render threads.
inline sequence::SequenceJob sequence_test_job(const std::filesystem::path& directory, int threads = 2) {
  sequence::SequenceJob job;
  job.frames = all_sequence_frames();
  job.pattern = sequence_pattern(directory);
  job.settings.width = job.settings.height = sequence_image_size;
  job.settings.threads = threads;
  return job;
}

// The names of every entry in `directory`, temporaries (".…pace-tmp-…") included.
inline std::set<std::string> directory_entries(const std::filesystem::path& directory) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) names.insert(entry.path().filename());
  return names;
}

// An image file as OpenImageIO reads it: RGBA floats and pace's frame attribute. Nothing when the
// file is missing, truncated or not an image.
struct FrameFile {
  int width = 0, height = 0, frame = -1;
  std::vector<float> rgba;
  [[nodiscard]] glm::vec4 pixel(int x, int y) const {
    const std::size_t at =
        4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
    return {rgba[at], rgba[at + 1], rgba[at + 2], rgba[at + 3]};
  }
};

inline std::optional<FrameFile> read_frame_file(const std::string& path) {
  auto input = OIIO::ImageInput::open(path);
  if (!input) {
    (void)OIIO::geterror();  // cleared, so that it is not printed at exit
    return std::nullopt;
  }
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.nchannels != 4) return std::nullopt;
  FrameFile file;
  file.width = spec.width;
  file.height = spec.height;
  file.frame = spec.get_int_attribute("pace:frame", -1);
  file.rgba.resize(4 * static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height));
  if (!input->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, file.rgba.data())) {
    (void)input->geterror();
    return std::nullopt;
  }
  return file;
}

}  // namespace pace::test
