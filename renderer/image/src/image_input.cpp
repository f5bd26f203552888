#include "pace/image/image_input.h"

#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include "image_attributes.h"
#include "pace/image/srgb.h"

namespace pace::image {
namespace {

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

std::optional<FrameRate> read_frame_rate(const std::string& path) {
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path);
  if (!input) throw std::runtime_error(fmt::format("{}: {}", path, OIIO::geterror()));
  const OIIO::ParamValue* attribute = input->spec().find_attribute(frames_per_second_attribute);
  if (!attribute) return std::nullopt;
  if (attribute->type() == OIIO::TypeRational) {
    const int* terms = static_cast<const int*>(attribute->data());
    return checked_frame_rate(terms[0], terms[1]);
  }
  if (attribute->type() == OIIO::TypeString) return frame_rate_from_text(attribute->get_string());
  if (attribute->type() == OIIO::TypeFloat) {
    const float fps = attribute->get_float();
    if (!(fps > 0) || fps > max_fps) return std::nullopt;
    return frame_rate_from_fps(fps);
  }
  return std::nullopt;
}

}  // namespace pace::image
