#include "exr_decoded.h"

#include <cstring>
#include <sstream>

#include <OpenEXR/ImfAttribute.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStdIO.h>
#include <OpenEXR/ImfVersion.h>
#include <OpenImageIO/imageio.h>
#include <catch2/catch.hpp>

namespace pace::test {

DecodedExr decoded_by_openexr(const std::string& path) {
  Imf::InputFile file(path.c_str());
  const Imf::Header& header = file.header();
  const Imath::Box2i window = header.dataWindow();
  const std::size_t width = static_cast<std::size_t>(window.max.x - window.min.x + 1);
  const std::size_t height = static_cast<std::size_t>(window.max.y - window.min.y + 1);
  DecodedExr decoded;
  for (auto i = header.begin(); i != header.end(); ++i) {
    Imf::StdOSStream stream;
    i.attribute().writeValueTo(stream, Imf::EXR_VERSION);
    const std::string bytes = stream.str();
    decoded.attributes[i.name()] = {i.attribute().typeName(), {bytes.begin(), bytes.end()}};
  }
  Imf::FrameBuffer frame;
  for (auto i = header.channels().begin(); i != header.channels().end(); ++i) {
    const std::size_t size = i.channel().type == Imf::HALF ? 2 : 4;
    auto& [type, pixels] = decoded.channels[i.name()];
    type = i.channel().type == Imf::HALF ? "half" : i.channel().type == Imf::FLOAT ? "float" : "uint";
    pixels.resize(size * width * height);
    frame.insert(i.name(), Imf::Slice(i.channel().type, reinterpret_cast<char*>(pixels.data()), size, size * width));
  }
  file.setFrameBuffer(frame);
  file.readPixels(window.min.y, window.max.y);
  return decoded;
}

DecodedExr decoded_by_openimageio(const std::string& path) {
  auto input = OIIO::ImageInput::open(path);
  REQUIRE(input != nullptr);
  const OIIO::ImageSpec& spec = input->spec();
  DecodedExr decoded;
  for (const OIIO::ParamValue& attribute : spec.extra_attribs) {
    const auto* first = static_cast<const unsigned char*>(attribute.data());
    std::vector<unsigned char> value;
    if (attribute.type() == OIIO::TypeString) {
      const std::string text = attribute.get_string();
      value.assign(text.begin(), text.end());
    } else {
      value.assign(first, first + attribute.type().size() * static_cast<std::size_t>(attribute.nvalues()));
    }
    decoded.attributes[attribute.name().string()] = {attribute.type().c_str(), value};
  }
  const std::size_t pixels = static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height);
  for (int c = 0; c < spec.nchannels; ++c) {
    const OIIO::TypeDesc format = spec.channelformat(c);
    auto& [type, bytes] = decoded.channels[spec.channelnames[static_cast<std::size_t>(c)]];
    type = format.c_str();
    bytes.resize(format.size() * pixels);
    REQUIRE(input->read_image(0, 0, c, c + 1, format, bytes.data()));
  }
  return decoded;
}

}  // namespace pace::test
