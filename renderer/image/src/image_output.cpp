#include "pace/image/image_output.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include "pace/image/atomic_file.h"
#include "pace/image/frame_rate.h"
#include "pace/image/srgb.h"

namespace pace::render {
namespace {

namespace fs = std::filesystem;

// Identical images must give identical files, so the file's date is not the wall clock.
constexpr const char* fixed_date_time = "2000:01:01 00:00:00";

enum class FileFormat { exr, png };

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

FileFormat format_of(const std::string& path) {
  if (has_extension(path, ".exr")) return FileFormat::exr;
  if (has_extension(path, ".png")) return FileFormat::png;
  const std::string extension = fs::path(path).extension().string();
  throw std::invalid_argument(
      fmt::format("{}: unsupported image extension \"{}\" (use .exr or .png)", path, extension));
}

const char* compression_name(ExrCompression compression) noexcept {
  switch (compression) {
    case ExrCompression::none: return "none";
    case ExrCompression::zip: return "zip";
    case ExrCompression::zips: return "zips";
    case ExrCompression::piz: return "piz";
    case ExrCompression::rle: return "rle";
    case ExrCompression::pxr24: return "pxr24";
    case ExrCompression::b44: return "b44";
    case ExrCompression::dwaa: return "dwaa";
  }
  return "zip";
}

OIIO::ImageSpec make_spec(const Image& image, FileFormat format, const OutputMetadata& metadata,
                          ExrCompression compression) {
  const OIIO::TypeDesc pixel_type = format == FileFormat::exr ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8;
  OIIO::ImageSpec spec(image.width, image.height, 3, pixel_type);
  spec.attribute("DateTime", fixed_date_time);
  spec.attribute("pace:scene_file", metadata.scene_file);
  if (format == FileFormat::exr) {
    const FrameRate rate = frame_rate_from_fps(metadata.fps);
    const std::array<int, 2> terms = {rate.numerator, rate.denominator};
    spec.attribute("FramesPerSecond", OIIO::TypeRational, terms.data());
    spec.attribute("pace:frame", metadata.frame);
    spec.attribute("compression", compression_name(compression));
    spec.attribute("oiio:ColorSpace", "Linear");
  } else {
    // PNG keeps only text chunks: the rate as "24" or "24000/1001".
    spec.attribute("FramesPerSecond", format_frame_rate(frame_rate_from_fps(metadata.fps)));
    spec.attribute("pace:frame", fmt::format("{}", metadata.frame));
    spec.attribute("oiio:ColorSpace", "sRGB");
  }
  return spec;
}

std::vector<std::uint8_t> srgb_bytes(const std::vector<float>& linear) {
  std::vector<std::uint8_t> bytes(linear.size());
  std::transform(linear.begin(), linear.end(), bytes.begin(), [](float v) { return encode_srgb8(v); });
  return bytes;
}

}  // namespace

bool has_extension(const std::string& path, std::string_view extension) {
  return lowercase(fs::path(path).extension().string()) == lowercase(std::string(extension));
}

void write_image(const Image& image, const std::string& path, const OutputMetadata& metadata,
                 ExrCompression compression) {
  const FileFormat format = format_of(path);
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != 3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
    throw std::invalid_argument(fmt::format("{}: image {}x{} has {} floats, expected 3 per pixel", path, image.width,
                                            image.height, image.rgb.size()));
  }
  // Encode into memory, then write the bytes ourselves: OpenEXR's writer does not report a full
  // disk (it leaves an empty file and says nothing), so every write() and fsync() is checked here.
  std::vector<unsigned char> encoded;
  {
    std::unique_ptr<OIIO::ImageOutput> output = OIIO::ImageOutput::create(path);
    if (!output) throw std::runtime_error(fmt::format("{}: {}", path, OIIO::geterror()));
    OIIO::Filesystem::IOVecOutput proxy(encoded);
    const OIIO::ImageSpec spec = make_spec(image, format, metadata, compression);
    bool written = output->set_ioproxy(&proxy) && output->open(path, spec);
    if (written) {
      if (format == FileFormat::exr) {
        written = output->write_image(OIIO::TypeDesc::FLOAT, image.rgb.data());
      } else {
        const std::vector<std::uint8_t> bytes = srgb_bytes(image.rgb);
        written = output->write_image(OIIO::TypeDesc::UINT8, bytes.data());
      }
      written = output->close() && written;
    }
    if (!written) {
      const std::string message = output->geterror();
      throw std::runtime_error(fmt::format("{}: {}", path, message.empty() ? OIIO::geterror() : message));
    }
  }

  write_file_atomically(path, encoded);
}

Image read_image(const std::string& path) {
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path);
  if (!input) throw std::runtime_error(fmt::format("{}: {}", path, OIIO::geterror()));
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    throw std::runtime_error(fmt::format("{}: image has no pixels", path));
  }
  const int channels = spec.nchannels;
  std::vector<float> all(static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) *
                         static_cast<std::size_t>(channels));
  if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, all.data())) {
    throw std::runtime_error(fmt::format("{}: {}", path, input->geterror()));
  }
  const bool srgb_encoded = !spec.format.is_floating_point();
  Image image = make_image(spec.width, spec.height);
  const std::size_t pixels = static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height);
  for (std::size_t p = 0; p < pixels; ++p) {
    for (std::size_t c = 0; c < 3; ++c) {
      const std::size_t source = std::min(c, static_cast<std::size_t>(channels) - 1);  // grey -> RGB
      const float value = all[p * static_cast<std::size_t>(channels) + source];
      image.rgb[3 * p + c] = srgb_encoded ? decode_srgb(value) : value;
    }
  }
  return image;
}

}  // namespace pace::render
