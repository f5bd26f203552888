#include "pace/pictures/animated_gif.h"

#include <array>
#include <cmath>
#include <stdexcept>

#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include "pace/base/atomic_file.h"
#include "pace/base/input_error.h"
#include "pace/image/srgb.h"
#include "pace/pictures/picture_limits.h"

namespace pace::pictures {
namespace {

// 8-bit sRGB pixels of a linear frame, row by row.
std::vector<unsigned char> display_pixels(const image::Image& image) {
  std::vector<unsigned char> pixels;
  pixels.reserve(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const glm::vec3 linear = image.pixel(x, y);
      for (int c = 0; c < 3; ++c) pixels.push_back(image::encode_srgb8(linear[c]));
    }
  return pixels;
}

}  // namespace

void write_animated_gif(const std::vector<SequenceFrame>& frames, const std::string& path, double fps) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw std::runtime_error(fmt::format("{}: {}", path, OIIO::geterror()));
  if (!out->supports("multiimage") || !out->supports("appendsubimage"))
    throw base::InputError(fmt::format("{}: this format cannot hold an animation; use .gif", path));
  image::Image image = read_sequence_frame(frames.front());
  const int width = image.width, height = image.height;
  base::AtomicFile file(path);
  const std::string temporary = file.temporary().string();
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  // GIF delays are in hundredths of a second; the writer derives them from this rational rate.
  const std::array<int, 2> rate = {static_cast<int>(std::lround(fps * 1000)), 1000};
  spec.attribute("FramesPerSecond", OIIO::TypeRational, rate.data());
  spec.attribute("oiio:LoopCount", 0);  // loop for ever
  const std::vector<OIIO::ImageSpec> specs(frames.size(), spec);
  if (!out->open(temporary, static_cast<int>(specs.size()), specs.data()))
    throw std::runtime_error(fmt::format("{}: {}", path, out->geterror()));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (i > 0) {
      image = read_sequence_frame(frames[i], width, height);
      if (!out->open(temporary, spec, OIIO::ImageOutput::AppendSubimage))
        throw std::runtime_error(fmt::format("{}: {}", path, out->geterror()));
    }
    const std::vector<unsigned char> pixels = display_pixels(image);
    if (!out->write_image(OIIO::TypeDesc::UINT8, pixels.data()))
      throw std::runtime_error(fmt::format("{}: frame {}: {}", path, frames[i].frame, out->geterror()));
  }
  if (!out->close()) throw std::runtime_error(fmt::format("{}: {}", path, out->geterror()));
  out.reset();
  file.commit();
}

void check_gif_fps(double fps) {
  if (!(fps > 0 && fps <= max_gif_fps))
    throw base::InputError(fmt::format("--fps {}: expected more than 0 and at most {}", fps, max_gif_fps));
}

}  // namespace pace::pictures
