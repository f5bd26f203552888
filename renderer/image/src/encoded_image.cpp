#include "pace/image/encoded_image.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/core.h>
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

namespace pace::render {
namespace {

// OpenImageIO picks its reader by file extension; the bytes' signature decides where there is one.
std::string name_for_format(std::span<const std::uint8_t> bytes, const std::string& hint) {
  const auto starts_with = [&](std::initializer_list<std::uint8_t> signature) {
    return bytes.size() >= signature.size() && std::equal(signature.begin(), signature.end(), bytes.begin());
  };
  if (starts_with({0x89, 'P', 'N', 'G'})) return "texture.png";
  if (starts_with({0xFF, 0xD8, 0xFF})) return "texture.jpg";
  const std::size_t slash = hint.rfind('/');
  if (hint.rfind("image/", 0) == 0 && slash != std::string::npos) return "texture." + hint.substr(slash + 1);
  return hint.empty() ? std::string("texture.png") : hint;
}

}  // namespace

Rgba8Image decode_rgba8(std::span<const std::uint8_t> bytes, const std::string& format_hint) {
  // IOMemReader only reads; it takes a non-const pointer for historical reasons.
  OIIO::Filesystem::IOMemReader memory(const_cast<std::uint8_t*>(bytes.data()), bytes.size());
  const std::string name = name_for_format(bytes, format_hint);
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(name, nullptr, &memory);
  if (!input) throw std::runtime_error(fmt::format("cannot decode the image: {}", OIIO::geterror()));
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) throw std::runtime_error("the image has no pixels");
  const std::uint64_t pixels = std::uint64_t(spec.width) * std::uint64_t(spec.height);
  if (pixels > max_decoded_image_pixels) {
    throw std::runtime_error(fmt::format("the image is {}x{}, more than the {} pixels a texture may have", spec.width,
                                         spec.height, max_decoded_image_pixels));
  }
  const int channels = std::min(spec.nchannels, 4);
  std::vector<std::uint8_t> stored(pixels * static_cast<std::uint64_t>(channels));
  if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, stored.data())) {
    throw std::runtime_error(fmt::format("cannot decode the image: {}", input->geterror()));
  }
  Rgba8Image image;
  image.width = spec.width;
  image.height = spec.height;
  image.rgba.resize(4 * pixels);
  for (std::uint64_t p = 0; p < pixels; ++p) {
    const std::uint8_t* in = &stored[p * static_cast<std::uint64_t>(channels)];
    std::uint8_t* out = &image.rgba[4 * p];
    const bool grey = channels < 3;
    out[0] = in[0];
    out[1] = grey ? in[0] : in[1];
    out[2] = grey ? in[0] : in[2];
    out[3] = channels == 2 ? in[1] : channels == 4 ? in[3] : 255;
  }
  return image;
}

}  // namespace pace::render
