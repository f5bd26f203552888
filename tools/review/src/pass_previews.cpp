#include "pace/review/pass_previews.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <string_view>
#include <unordered_map>

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/strutil.h>
#include <fmt/core.h>
#include <zlib.h>

#include "pace/base/input_error.h"
#include "pace/image/image_output.h"
#include "pace/measure/cryptomatte_layer.h"

namespace pace::review {
namespace {

using base::InputError;

// Where a frame's passes are among its channels (-1: absent).
struct PassChannels {
  int depth = -1;
  int normal[3] = {-1, -1, -1};
  int motion[2] = {-1, -1};
  measure::CryptomatteLayer matte;  // the Cryptomatte layer of object names and its ranks' channels

  [[nodiscard]] bool has_normal() const noexcept { return normal[2] >= 0; }
  [[nodiscard]] bool has_motion() const noexcept { return motion[1] >= 0; }
  [[nodiscard]] bool has_matte() const noexcept { return !matte.ranks.empty(); }
  [[nodiscard]] bool any() const noexcept { return depth >= 0 || has_normal() || has_motion() || has_matte(); }
  // What the picker offers, as the error messages name it.
  [[nodiscard]] std::string description() const {
    std::string text;
    const auto add = [&](std::string_view name) { text += (text.empty() ? "" : ", ") + std::string(name); };
    if (depth >= 0) add("depth (Z)");
    if (has_normal()) add("normal (N.X, N.Y, N.Z)");
    if (has_motion()) add("motion (motion.X, motion.Y)");
    if (has_matte()) add(fmt::format("{} with {} ranks", matte.name, matte.ranks.size()));
    return text.empty() ? "no passes" : text;
  }
};

PassChannels find_passes(const OIIO::ImageSpec& spec) {
  PassChannels passes;
  passes.depth = spec.channelindex("Z");
  for (int axis = 0; axis < 3; ++axis) passes.normal[axis] = spec.channelindex(std::string("N.") + "XYZ"[axis]);
  if (std::find(std::begin(passes.normal), std::end(passes.normal), -1) != std::end(passes.normal))
    passes.normal[2] = -1;
  for (int axis = 0; axis < 2; ++axis) passes.motion[axis] = spec.channelindex(std::string("motion.") + "XY"[axis]);
  if (passes.motion[0] < 0) passes.motion[1] = -1;
  passes.matte = measure::find_cryptomatte_object_layer(spec);
  return passes;
}

// A frame's pixels, every channel as float, and where its passes are.
struct FramePixels {
  int channels = 0;
  std::vector<float> values;  // pixel by pixel, channel by channel
  PassChannels passes;
  std::map<std::string, std::uint32_t> manifest;  // the matte's names and ID bits

  [[nodiscard]] float at(std::size_t pixel, int channel) const noexcept {
    return values[pixel * static_cast<std::size_t>(channels) + static_cast<std::size_t>(channel)];
  }
};

FramePixels read_frame(const std::string& path, int width, int height) {
  auto input = OIIO::ImageInput::open(path);
  if (!input) throw InputError(fmt::format("{}: cannot read the frame's passes: {}", path, OIIO::geterror()));
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width != width || spec.height != height)
    throw InputError(
        fmt::format("{}: {}×{}, but the review's frames are {}×{}", path, spec.width, spec.height, width, height));
  FramePixels frame;
  frame.channels = spec.nchannels;
  frame.passes = find_passes(spec);
  if (frame.passes.has_matte()) frame.manifest = measure::read_cryptomatte_manifest(path, spec, frame.passes.matte);
  frame.values.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                      static_cast<std::size_t>(spec.nchannels));
  if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeFloat, frame.values.data()))
    throw InputError(fmt::format("{}: cannot read the frame's passes: {}", path, input->geterror()));
  return frame;
}

// The manifests' names by the bits of their IDs (the manifest writes them as 8 hex digits).
using ManifestNames = std::map<std::uint32_t, std::string>;

std::uint32_t float_bits(float value) noexcept {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

void add_manifest(const FramePixels& frame, ManifestNames& names) {
  for (const auto& [name, bits] : frame.manifest) names.emplace(bits, name);
}

// The whole sequence's ranges, for one normalisation of every frame.
struct SequenceRanges {
  double near = std::numeric_limits<double>::infinity();
  double far = -std::numeric_limits<double>::infinity();
  double motion = 0;      // the greatest |motion|, pixels
  std::size_t ranks = 0;  // ranks with coverage anywhere
};

void extend_ranges(const FramePixels& frame, std::size_t pixels, SequenceRanges& ranges) {
  const PassChannels& passes = frame.passes;
  for (std::size_t p = 0; p < pixels; ++p) {
    if (passes.depth >= 0) {
      const double z = frame.at(p, passes.depth);
      if (std::isfinite(z)) {
        ranges.near = std::min(ranges.near, z);
        ranges.far = std::max(ranges.far, z);
      }
    }
    if (passes.has_motion()) {
      const double m = std::hypot(frame.at(p, passes.motion[0]), frame.at(p, passes.motion[1]));
      if (std::isfinite(m)) ranges.motion = std::max(ranges.motion, m);
    }
    for (std::size_t rank = ranges.ranks; rank < passes.matte.ranks.size(); ++rank)
      if (frame.at(p, passes.matte.ranks[rank].coverage) > 0) ranges.ranks = rank + 1;
  }
}

// round(255 · t), t clamped to [0, 1]; NaN → 0.
unsigned char level(double t) noexcept {
  if (!(t > 0)) return 0;
  return static_cast<unsigned char>(std::lround(255 * std::min(t, 1.0)));
}

// Planes of width-pixel rows, each row as differences from the left pixel, zlib, base64.
std::string packed(std::vector<unsigned char> planes, int width) {
  const auto row = static_cast<std::size_t>(width);
  for (std::size_t start = 0; start < planes.size(); start += row)
    for (std::size_t x = row - 1; x > 0; --x)
      planes[start + x] = static_cast<unsigned char>(planes[start + x] - planes[start + x - 1]);
  uLongf size = compressBound(static_cast<uLong>(planes.size()));
  std::string compressed(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(compressed.data()), &size, planes.data(), static_cast<uLong>(planes.size()),
                Z_DEFAULT_COMPRESSION) != Z_OK)
    throw std::runtime_error("zlib could not compress the pass previews");
  compressed.resize(size);
  return OIIO::Strutil::base64_encode(compressed);
}

nlohmann::json frame_previews(const FramePixels& frame, std::size_t pixels, int width, const SequenceRanges& ranges,
                              const std::unordered_map<std::uint32_t, std::uint16_t>& object_index) {
  const PassChannels& passes = frame.passes;
  nlohmann::json previews = nlohmann::json::object();
  if (passes.depth >= 0) {
    std::vector<unsigned char> plane(pixels, 0);
    const double span = ranges.far - ranges.near;
    for (std::size_t p = 0; p < pixels; ++p) {
      const double z = frame.at(p, passes.depth);
      if (std::isfinite(z))
        plane[p] = static_cast<unsigned char>(1 + std::lround(span > 0 ? 254 * (ranges.far - z) / span : 254));
    }
    previews["depth"] = packed(std::move(plane), width);
  }
  if (passes.has_motion()) {
    std::vector<unsigned char> plane(pixels, 0);
    for (std::size_t p = 0; p < pixels; ++p)
      if (ranges.motion > 0)
        plane[p] = level(std::hypot(frame.at(p, passes.motion[0]), frame.at(p, passes.motion[1])) / ranges.motion);
    previews["motion"] = packed(std::move(plane), width);
  }
  if (passes.has_normal()) {
    std::vector<unsigned char> planes(3 * pixels);
    for (std::size_t axis = 0; axis < 3; ++axis)
      for (std::size_t p = 0; p < pixels; ++p)
        planes[axis * pixels + p] = level(0.5 + 0.5 * frame.at(p, passes.normal[axis]));
    previews["normal"] = packed(std::move(planes), width);
  }
  if (passes.has_matte() && ranges.ranks > 0) {
    std::vector<unsigned char> planes(3 * ranges.ranks * pixels, 0);
    for (std::size_t rank = 0; rank < ranges.ranks; ++rank) {
      unsigned char* low = planes.data() + 3 * rank * pixels;
      unsigned char* high = low + pixels;
      unsigned char* coverage = high + pixels;
      const auto [id_channel, coverage_channel] = passes.matte.ranks[rank];
      for (std::size_t p = 0; p < pixels; ++p) {
        const float cover = frame.at(p, coverage_channel);
        if (!(cover > 0)) continue;
        const auto found = object_index.find(float_bits(frame.at(p, id_channel)));
        if (found == object_index.end()) continue;
        low[p] = static_cast<unsigned char>(found->second & 0xff);
        high[p] = static_cast<unsigned char>(found->second >> 8);
        coverage[p] = level(cover);
      }
    }
    previews["matte"] = packed(std::move(planes), width);
  }
  return previews;
}

}  // namespace

nlohmann::json pass_previews_json(const std::vector<PassSource>& frames, int width, int height) {
  if (frames.empty() || !image::has_extension(frames.front().path, ".exr")) return nullptr;
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);

  // First the whole sequence's ranges and names, then each frame normalised by them.
  SequenceRanges ranges;
  ManifestNames names;
  PassChannels first;
  for (const PassSource& source : frames) {
    const FramePixels frame = read_frame(source.path, width, height);
    if (&source == &frames.front()) {
      if (!frame.passes.any()) return nullptr;
      first = frame.passes;
    } else if (frame.passes.description() != first.description()) {
      throw InputError(fmt::format("{}: has {}, but frame {} has {}: every frame of the review needs the same passes",
                                   source.path, frame.passes.description(), frames.front().frame, first.description()));
    }
    add_manifest(frame, names);
    extend_ranges(frame, pixels, ranges);
  }
  if (names.size() > max_matte_objects)
    throw InputError(fmt::format("{}: the manifests name {} objects; the review's matte tells at most {} apart",
                                 frames.front().path, names.size(), max_matte_objects));
  std::vector<std::string> objects;
  for (const auto& entry : names) objects.push_back(entry.second);
  std::sort(objects.begin(), objects.end());
  objects.erase(std::unique(objects.begin(), objects.end()), objects.end());
  std::unordered_map<std::uint32_t, std::uint16_t> object_index;  // ID bits -> 1 + index in objects
  for (const auto& [bits, name] : names)
    object_index[bits] =
        static_cast<std::uint16_t>(1 + (std::lower_bound(objects.begin(), objects.end(), name) - objects.begin()));

  nlohmann::json data = {{"width", width}, {"height", height}};
  if (first.depth >= 0) {
    const bool hit = ranges.near <= ranges.far;
    data["depth"] = {{"near", hit ? nlohmann::json(ranges.near) : nullptr},
                     {"far", hit ? nlohmann::json(ranges.far) : nullptr}};
  }
  if (first.has_motion()) data["motion"] = {{"max", ranges.motion}};
  if (first.has_normal()) data["normal"] = nlohmann::json::object();
  if (first.has_matte()) data["matte"] = {{"layer", first.matte.name}, {"objects", objects}, {"ranks", ranges.ranks}};
  nlohmann::json previews = nlohmann::json::array();
  for (const PassSource& source : frames) {
    nlohmann::json frame = frame_previews(read_frame(source.path, width, height), pixels, width, ranges, object_index);
    frame["frame"] = source.frame;
    previews.push_back(std::move(frame));
  }
  data["frames"] = std::move(previews);
  return data;
}

}  // namespace pace::review
