#pragma once
// Shared by the compare tests: a scratch directory, test images written with OIIO, and
// the reference tool /usr/bin/idiff run on the same files.

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <OpenImageIO/imagebuf.h>

#include "scratch_directory.h"

namespace pace::test {

// Channel value at (x, y, channel), in [0, 1] for PNG.
using PixelFunction = std::function<float(int x, int y, int channel)>;

// Writes an RGB image (RGBA with channels = 4, channel 3 alpha); the file's extension picks the
// format and `type` its pixel type (PNG is 8-bit; EXR takes half or float).
inline void write_test_image(const std::string& path, int width, int height, const PixelFunction& value,
                             OIIO::TypeDesc type = OIIO::TypeUInt8, int channels = 3) {
  OIIO::ImageBuf image(OIIO::ImageSpec(width, height, channels, OIIO::TypeFloat));
  std::vector<float> pixel(static_cast<std::size_t>(channels));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < channels; ++c) pixel[std::size_t(c)] = value(x, y, c);
      image.setpixel(x, y, pixel.data(), channels);
    }
  if (!image.write(path, type)) throw std::runtime_error("cannot write " + path + ": " + image.geterror());
}

// A smooth, clearly non-constant image whose 8-bit values are exact: channel c of pixel
// (x, y) is ((7x + 5y + 60c) mod 200 + 20) / 255.
inline float gradient(int x, int y, int c) { return float((7 * x + 5 * y + 60 * c) % 200 + 20) / 255.0f; }

// Runs `idiff ARGS FILE_A FILE_B` quietly and returns its exit code.
inline int idiff_exit_code(const std::string& arguments, const std::string& a, const std::string& b) {
  const std::string command = std::string(PACE_IDIFF) + " " + arguments + " '" + a + "' '" + b + "' > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status)) throw std::runtime_error("could not run " + command);
  return WEXITSTATUS(status);
}

}  // namespace pace::test
