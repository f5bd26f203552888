#include "pace/image/image_output.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include "pace/base/atomic_file.h"
#include "pace/image/frame_rate.h"
#include "pace/image/srgb.h"

namespace pace::image {
namespace {

namespace fs = std::filesystem;

// Identical images must give identical files, so the file's date is not the wall clock.
constexpr const char* fixed_date_time = "2000:01:01 00:00:00";
// PNG encoding settings (libpng's PNG_FILTER_NONE is 0x08).
constexpr int png_compression_level = 3;
constexpr int png_filter_none = 0x08;
// The scene background, so that a reader can put a straight-alpha PNG back over it.
constexpr const char* background_attribute = "pace:background";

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

// The passes after R, G, B, A: 32-bit float, so depths and vectors keep their precision.
void add_aov_channels(const Image& image, OIIO::ImageSpec& spec) {
  if (image.aov_names.empty()) return;
  spec.channelformats.assign(Image::channels, spec.format);
  for (const std::string& name : image.aov_names) {
    spec.channelnames.push_back(name);
    spec.channelformats.push_back(OIIO::TypeDesc::FLOAT);
  }
  spec.nchannels = static_cast<int>(spec.channelnames.size());
  for (const auto& [name, value] : image.aov_attributes) spec.attribute(name, value);
}

// R, G, B, A and the passes of each pixel side by side, as OpenImageIO writes them.
std::vector<float> interleaved_channels(const Image& image) {
  const std::size_t extra = image.aov_names.size();
  const std::size_t stride = Image::channels + extra;
  const std::size_t pixels = image.rgba.size() / Image::channels;
  std::vector<float> all(pixels * stride);
  for (std::size_t p = 0; p < pixels; ++p) {
    std::copy_n(&image.rgba[p * Image::channels], Image::channels, &all[p * stride]);
    std::copy_n(&image.aovs[p * extra], extra, &all[p * stride + Image::channels]);
  }
  return all;
}

OIIO::ImageSpec make_spec(const Image& image, FileFormat format, const OutputMetadata& metadata,
                          ExrCompression compression) {
  const OIIO::TypeDesc pixel_type = format == FileFormat::exr ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8;
  OIIO::ImageSpec spec(image.width, image.height, static_cast<int>(Image::channels), pixel_type);  // R, G, B, A
  spec.alpha_channel = 3;
  add_aov_channels(image, spec);
  spec.attribute("DateTime", fixed_date_time);
  spec.attribute("pace:scene_file", metadata.scene_file);
  if (format == FileFormat::exr) {
    const FrameRate rate = frame_rate_from_fps(metadata.fps);
    const std::array<int, 2> terms = {rate.numerator, rate.denominator};
    spec.attribute("FramesPerSecond", OIIO::TypeRational, terms.data());
    spec.attribute("pace:frame", metadata.frame);
    spec.attribute("compression", compression_name(compression));
    spec.attribute("oiio:ColorSpace", "Linear");
    spec.attribute(background_attribute, OIIO::TypeVector, &image.background[0]);  // OpenEXR's v3f
  } else {
    // PNG keeps only text chunks: the rate as "24" or "24000/1001".
    spec.attribute("FramesPerSecond", format_frame_rate(frame_rate_from_fps(metadata.fps)));
    spec.attribute("pace:frame", fmt::format("{}", metadata.frame));
    spec.attribute("oiio:ColorSpace", "sRGB");
    spec.attribute(background_attribute,
                   fmt::format("{} {} {}", image.background.r, image.background.g, image.background.b));
    // The bytes are straight alpha already: OpenImageIO must not divide them by alpha again.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    // zlib level 3 and no row filter: about 5x faster to encode than libpng's defaults (level 6,
    // adaptive filters) on rendered frames, for files about 1.3x larger (bench/README.md).
    spec.attribute("png:compressionLevel", png_compression_level);
    spec.attribute("png:filter", png_filter_none);
  }
  return spec;
}

// PNG bytes: straight (unassociated) alpha, as the PNG specification defines it. A covered part of
// a pixel shows the foreground colour F = (RGB - (1 - A) * background) / A; a pixel nothing covers
// keeps the background colour, which straight alpha ignores. Colour sRGB-encoded, alpha linear.
std::vector<std::uint8_t> png_bytes(const Image& image) {
  std::vector<std::uint8_t> bytes(image.rgba.size());
  for (std::size_t at = 0; at < image.rgba.size(); at += Image::channels) {
    const glm::vec3 seen(image.rgba[at], image.rgba[at + 1], image.rgba[at + 2]);
    const float alpha = std::clamp(image.rgba[at + 3], 0.0f, 1.0f);
    const glm::vec3 straight = alpha > 0.0f ? (seen - (1.0f - alpha) * image.background) / alpha : seen;
    for (int c = 0; c < 3; ++c) bytes[at + c] = encode_srgb8(straight[c]);
    bytes[at + 3] = static_cast<std::uint8_t>(std::lround(alpha * 255.0f));
  }
  return bytes;
}

glm::vec3 background_of(const OIIO::ImageSpec& spec) {
  const OIIO::ParamValue* found = spec.find_attribute(background_attribute);
  if (found == nullptr) return glm::vec3(0.0f);
  if (found->type().basetype == OIIO::TypeDesc::FLOAT && found->type().aggregate == OIIO::TypeDesc::VEC3) {
    const auto* value = static_cast<const float*>(found->data());
    return {value[0], value[1], value[2]};
  }
  glm::vec3 value(0.0f);
  std::istringstream text(found->get_string());
  text >> value.r >> value.g >> value.b;
  return text.fail() ? glm::vec3(0.0f) : value;
}

}  // namespace

bool has_extension(const std::string& path, std::string_view extension) {
  return lowercase(fs::path(path).extension().string()) == lowercase(std::string(extension));
}

void write_image(const Image& image, const std::string& path, const OutputMetadata& metadata,
                 ExrCompression compression) {
  const FileFormat format = format_of(path);
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() !=
          Image::channels * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
    throw std::invalid_argument(fmt::format("{}: image {}x{} has {} floats, expected {} per pixel", path, image.width,
                                            image.height, image.rgba.size(), Image::channels));
  }
  if (!image.aov_names.empty() &&
      (format != FileFormat::exr ||
       image.aovs.size() != image.aov_names.size() * (image.rgba.size() / Image::channels))) {
    throw std::invalid_argument(fmt::format("{}: passes ({} channels) need an EXR file with {} floats per pixel", path,
                                            image.aov_names.size(), image.aov_names.size()));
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
      if (format == FileFormat::exr && !image.aov_names.empty()) {
        const std::vector<float> all = interleaved_channels(image);
        written = output->write_image(OIIO::TypeDesc::FLOAT, all.data());
      } else if (format == FileFormat::exr) {
        written = output->write_image(OIIO::TypeDesc::FLOAT, image.rgba.data());
      } else {
        const std::vector<std::uint8_t> bytes = png_bytes(image);
        written = output->write_image(OIIO::TypeDesc::UINT8, bytes.data());
      }
      written = output->close() && written;
    }
    if (!written) {
      const std::string message = output->geterror();
      throw std::runtime_error(fmt::format("{}: {}", path, message.empty() ? OIIO::geterror() : message));
    }
  }

  base::write_file_atomically(path, encoded);
}

Image read_image(const std::string& path) {
  // Straight-alpha files (PNG) as stored, not multiplied by alpha: decoding sRGB comes first.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path, &config);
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
  const int alpha_channel = spec.alpha_channel >= 0 && spec.alpha_channel < channels ? spec.alpha_channel : -1;
  const bool straight = alpha_channel >= 0 && spec.get_int_attribute("oiio:UnassociatedAlpha", 0) != 0;
  // Colour channels: the first three that are not alpha; grey is replicated.
  std::vector<std::size_t> colour;
  for (int c = 0; c < channels && colour.size() < 3; ++c)
    if (c != alpha_channel) colour.push_back(static_cast<std::size_t>(c));
  if (colour.empty()) colour.push_back(0);
  while (colour.size() < 3) colour.push_back(colour.back());

  Image image = make_image(spec.width, spec.height);
  image.background = background_of(spec);
  const std::size_t pixels = static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height);
  for (std::size_t p = 0; p < pixels; ++p) {
    const float* source = &all[p * static_cast<std::size_t>(channels)];
    const float alpha = alpha_channel >= 0 ? source[alpha_channel] : 1.0f;
    glm::vec3 rgb;
    for (int c = 0; c < 3; ++c) {
      const float value = source[colour[static_cast<std::size_t>(c)]];
      rgb[c] = srgb_encoded ? decode_srgb(value) : value;
    }
    // Straight alpha back to what the frame showed: the foreground over the background.
    if (straight) rgb = alpha * rgb + (1.0f - alpha) * image.background;
    image.set_pixel(static_cast<int>(p % static_cast<std::size_t>(spec.width)),
                    static_cast<int>(p / static_cast<std::size_t>(spec.width)), rgb, alpha);
  }
  return image;
}

std::vector<std::string> read_channel_names(const std::string& path) {
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path);
  if (!input) {
    (void)OIIO::geterror();  // cleared, so it does not surface in a later message
    return {};
  }
  return input->spec().channelnames;
}

}  // namespace pace::image
