#include "pace/measure/cryptomatte_coverage.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <string_view>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "pace/base/closest_match.h"
#include "pace/base/input_error.h"
#include "pace/measure/cryptomatte_header_oiio.h"
#include "pace/measure/cryptomatte_layer.h"
#include "pace/world/render_limits.h"

namespace pace::measure {
namespace {

// OpenImageIO's messages may span lines; a bad-input message is one.
std::string first_message_line(std::string text) {
  if (const auto end = text.find('\n'); end != std::string::npos) text.resize(end);
  return text.empty() ? "cannot be read" : text;
}

// The manifest's IDs of `objects`, as the bits of their float IDs.
std::vector<std::uint32_t> manifest_object_ids(const std::string& file, const CryptomatteHeader& header,
                                               const CryptomatteLayer& layer, const std::vector<std::string>& objects) {
  const std::map<std::string, std::uint32_t> manifest = read_cryptomatte_manifest(file, header, layer);
  std::vector<std::string> names;
  for (const auto& entry : manifest) names.push_back(entry.first);
  std::vector<std::uint32_t> ids;
  for (const std::string& object : objects) {
    const auto found = manifest.find(object);
    if (found == manifest.end()) {
      const std::string where = fmt::format("--object (Cryptomatte layer \"{}\")", layer.name);
      throw base::InputError(fmt::format("{}: {}", file, base::unknown_value_message(where, object, names)));
    }
    ids.push_back(found->second);
  }
  return ids;
}

void check_window(const std::string& file, const char* what, int width, int height) {
  if (width < 1 || height < 1 || width > world::max_image_side || height > world::max_image_side) {
    throw base::InputError(fmt::format("{}: the {} window is {}x{}; expected sides from 1 to {} pixels", file, what,
                                       width, height, world::max_image_side));
  }
}

}  // namespace

std::vector<CoverageImage> read_object_coverage(const std::string& file, const std::vector<std::string>& objects) {
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(file);
  if (!input) throw base::InputError(fmt::format("{}: {}", file, first_message_line(OIIO::geterror())));
  // Multi-part EXRs: the first part that holds an object layer.
  CryptomatteLayer layer;
  int subimage = 0;
  std::vector<std::string> layers;
  for (int part = 0; input->seek_subimage(part, 0); ++part) {
    layer = find_cryptomatte_object_layer(cryptomatte_header(input->spec()));
    layers.insert(layers.end(), layer.layers.begin(), layer.layers.end());
    if (layer.found()) {
      subimage = part;
      break;
    }
  }
  if (!layer.found()) {
    throw base::InputError(
        layers.empty()
            ? fmt::format("{}: no Cryptomatte (expected header attributes cryptomatte/<key>/name; render with "
                          "--aov cryptomatte)",
                          file)
            : fmt::format("{}: no Cryptomatte object layer (\"...CryptoObject\"); the file has {}", file,
                          fmt::format("\"{}\"", fmt::join(layers, "\", \""))));
  }
  input->seek_subimage(subimage, 0);
  const OIIO::ImageSpec spec = input->spec();
  const std::vector<std::uint32_t> ids = manifest_object_ids(file, cryptomatte_header(spec), layer, objects);
  if (layer.ranks.empty()) {
    throw base::InputError(
        fmt::format("{}: layer \"{}\": no channels {}00.R, .G, .B, .A", file, layer.name, layer.name));
  }
  check_window(file, "display", spec.full_width, spec.full_height);
  check_window(file, "data", spec.width, spec.height);

  // The channels from the first rank's to the last's, read at once (Cryptomatte keeps them together).
  int first = spec.nchannels, last = 0;
  for (const CryptomatteRank& rank : layer.ranks)
    for (const int c : {rank.id, rank.coverage}) first = std::min(first, c), last = std::max(last, c);
  const auto count = static_cast<std::size_t>(last - first + 1);
  const auto pixels = static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height);
  std::vector<float> values(pixels * count);
  if (!input->read_image(subimage, 0, first, last + 1, OIIO::TypeFloat, values.data()))
    throw base::InputError(fmt::format("{}: {}", file, first_message_line(input->geterror())));

  std::vector<CoverageImage> result;
  for (std::size_t o = 0; o < objects.size(); ++o) {
    CoverageImage image{spec.full_width,
                        spec.full_height,
                        spec.x - spec.full_x,
                        spec.y - spec.full_y,
                        spec.width,
                        spec.height,
                        std::vector<float>(pixels, 0.0f)};
    for (std::size_t p = 0; p < pixels; ++p) {
      const float* pixel = &values[p * count];
      for (const CryptomatteRank& rank : layer.ranks) {
        if (std::bit_cast<std::uint32_t>(pixel[rank.id - first]) != ids[o]) continue;
        const float coverage = pixel[rank.coverage - first];
        if (!std::isfinite(coverage)) {
          throw base::InputError(
              fmt::format("{}: pixel ({}, {}): coverage {} of \"{}\" in {}: expected a finite "
                          "number",
                          file, spec.x + static_cast<int>(p % spec.width), spec.y + static_cast<int>(p / spec.width),
                          coverage, objects[o], spec.channel_name(rank.coverage)));
        }
        image.coverage[p] += coverage;
      }
    }
    result.push_back(std::move(image));
  }
  return result;
}

CryptomatteHeader cryptomatte_header(const OIIO::ImageSpec& spec) {
  CryptomatteHeader header{{spec.channelnames.begin(), spec.channelnames.end()}, {}};
  for (const OIIO::ParamValue& attribute : spec.extra_attribs)
    if (attribute.type() == OIIO::TypeString) header.strings.emplace_back(attribute.name(), attribute.get_string());
  return header;
}

}  // namespace pace::measure
