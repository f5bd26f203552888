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
#include "pace/measure/cryptomatte_header_oiio.h"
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

PassChannels find_passes(const OIIO::ImageSpec& spec, const measure::CryptomatteHeader& header) {
  PassChannels passes;
  passes.depth = spec.channelindex("Z");
  for (int axis = 0; axis < 3; ++axis) passes.normal[axis] = spec.channelindex(std::string("N.") + "XYZ"[axis]);
  if (std::find(std::begin(passes.normal), std::end(passes.normal), -1) != std::end(passes.normal))
    passes.normal[2] = -1;
  for (int axis = 0; axis < 2; ++axis) passes.motion[axis] = spec.channelindex(std::string("motion.") + "XY"[axis]);
  if (passes.motion[0] < 0) passes.motion[1] = -1;
  passes.matte = measure::find_cryptomatte_object_layer(header);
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
  const measure::CryptomatteHeader header = measure::cryptomatte_header(spec);
  frame.passes = find_passes(spec, header);
  if (frame.passes.has_matte()) frame.manifest = measure::read_cryptomatte_manifest(path, header, frame.passes.matte);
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

// What the previews need of a frame, kept from its one reading until the whole sequence's ranges
// are known: the values those ranges normalise, as read (Z; |motion| as std::hypot of the floats
// gives it), the normal planes already packed (they need no range), and per Cryptomatte rank up to
// the last this frame covers, each pixel's ID bits and coverage. About 4 + 4 + 6 · ranks bytes a
// pixel with every pass, in place of the frame's every channel as floats.
struct KeptPasses {
  std::vector<float> depth;   // Z, when there is depth
  std::vector<float> motion;  // |motion| in pixels, when there is motion
  std::string normal;         // packed() planes, when there are normals
  struct Rank {
    std::vector<std::uint32_t> ids;       // the ID's bits where covered
    std::vector<std::uint16_t> coverage;  // 0: not covered (NaN or <= 0), else 1 + level(coverage)
  };
  bool matte = false;       // the frame has a Cryptomatte layer
  std::vector<Rank> ranks;  // those with no coverage have no pixels

  [[nodiscard]] std::size_t bytes() const noexcept {
    std::size_t total = sizeof(float) * (depth.size() + motion.size()) + normal.size();
    for (const Rank& rank : ranks)
      total += sizeof(std::uint32_t) * rank.ids.size() + sizeof(std::uint16_t) * rank.coverage.size();
    return total;
  }
};

KeptPasses keep_passes(const FramePixels& frame, std::size_t pixels, int width, SequenceRanges& ranges) {
  const PassChannels& passes = frame.passes;
  KeptPasses kept;
  if (passes.depth >= 0) {
    kept.depth.resize(pixels);
    for (std::size_t p = 0; p < pixels; ++p) {
      const float z = frame.at(p, passes.depth);
      kept.depth[p] = z;
      if (std::isfinite(z)) {
        ranges.near = std::min(ranges.near, static_cast<double>(z));
        ranges.far = std::max(ranges.far, static_cast<double>(z));
      }
    }
  }
  if (passes.has_motion()) {
    kept.motion.resize(pixels);
    for (std::size_t p = 0; p < pixels; ++p) {
      const float m = std::hypot(frame.at(p, passes.motion[0]), frame.at(p, passes.motion[1]));
      kept.motion[p] = m;
      if (std::isfinite(m)) ranges.motion = std::max(ranges.motion, static_cast<double>(m));
    }
  }
  if (passes.has_normal()) {
    std::vector<unsigned char> planes(3 * pixels);
    for (std::size_t axis = 0; axis < 3; ++axis)
      for (std::size_t p = 0; p < pixels; ++p)
        planes[axis * pixels + p] = level(0.5 + 0.5 * frame.at(p, passes.normal[axis]));
    kept.normal = packed(std::move(planes), width);
  }
  kept.matte = passes.has_matte();
  for (std::size_t rank = 0; rank < passes.matte.ranks.size(); ++rank) {
    const auto [id_channel, coverage_channel] = passes.matte.ranks[rank];
    KeptPasses::Rank kept_rank{std::vector<std::uint32_t>(pixels, 0), std::vector<std::uint16_t>(pixels, 0)};
    bool covered = false;
    for (std::size_t p = 0; p < pixels; ++p) {
      const float cover = frame.at(p, coverage_channel);
      if (!(cover > 0)) continue;
      covered = true;
      kept_rank.ids[p] = float_bits(frame.at(p, id_channel));
      kept_rank.coverage[p] = static_cast<std::uint16_t>(1 + level(cover));
    }
    if (!covered) continue;
    kept.ranks.resize(rank + 1);
    kept.ranks[rank] = std::move(kept_rank);
    ranges.ranks = std::max(ranges.ranks, rank + 1);
  }
  return kept;
}

nlohmann::json frame_previews(const KeptPasses& kept, std::size_t pixels, int width, const SequenceRanges& ranges,
                              const std::unordered_map<std::uint32_t, std::uint16_t>& object_index) {
  nlohmann::json previews = nlohmann::json::object();
  if (!kept.depth.empty()) {
    std::vector<unsigned char> plane(pixels, 0);
    const double span = ranges.far - ranges.near;
    for (std::size_t p = 0; p < pixels; ++p) {
      const double z = kept.depth[p];
      if (std::isfinite(z))
        plane[p] = static_cast<unsigned char>(1 + std::lround(span > 0 ? 254 * (ranges.far - z) / span : 254));
    }
    previews["depth"] = packed(std::move(plane), width);
  }
  if (!kept.motion.empty()) {
    std::vector<unsigned char> plane(pixels, 0);
    for (std::size_t p = 0; p < pixels; ++p)
      if (ranges.motion > 0) plane[p] = level(kept.motion[p] / ranges.motion);
    previews["motion"] = packed(std::move(plane), width);
  }
  if (!kept.normal.empty()) previews["normal"] = kept.normal;
  if (kept.matte && ranges.ranks > 0) {
    std::vector<unsigned char> planes(3 * ranges.ranks * pixels, 0);
    for (std::size_t rank = 0; rank < kept.ranks.size(); ++rank) {
      const KeptPasses::Rank& kept_rank = kept.ranks[rank];
      if (kept_rank.ids.empty()) continue;  // no coverage in this frame
      unsigned char* low = planes.data() + 3 * rank * pixels;
      unsigned char* high = low + pixels;
      unsigned char* coverage = high + pixels;
      for (std::size_t p = 0; p < pixels; ++p) {
        if (kept_rank.coverage[p] == 0) continue;
        const auto found = object_index.find(kept_rank.ids[p]);
        if (found == object_index.end()) continue;
        low[p] = static_cast<unsigned char>(found->second & 0xff);
        high[p] = static_cast<unsigned char>(found->second >> 8);
        coverage[p] = static_cast<unsigned char>(kept_rank.coverage[p] - 1);
      }
    }
    previews["matte"] = packed(std::move(planes), width);
  }
  return previews;
}

}  // namespace

nlohmann::json pass_previews_json(const std::vector<PassSource>& frames, int width, int height,
                                  std::size_t kept_bytes_limit) {
  if (frames.empty() || !image::has_extension(frames.front().path, ".exr")) return nullptr;
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);

  // Each frame read once (past kept_bytes_limit, twice): the whole sequence's ranges and names, and
  // what each frame's previews need; then each frame normalised by them.
  SequenceRanges ranges;
  ManifestNames names;
  PassChannels first;
  std::vector<KeptPasses> kept;  // the first frames', normalised once the ranges are known
  std::size_t kept_bytes = 0;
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
    KeptPasses passes = keep_passes(frame, pixels, width, ranges);
    kept_bytes += passes.bytes();
    if (kept_bytes <= kept_bytes_limit) kept.push_back(std::move(passes));  // a prefix: kept_bytes only grows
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
  for (std::size_t i = 0; i < frames.size(); ++i) {
    // Frames past the limit are read again; their ranges are in `ranges` already.
    SequenceRanges unused;
    const KeptPasses again =
        i < kept.size() ? KeptPasses{} : keep_passes(read_frame(frames[i].path, width, height), pixels, width, unused);
    nlohmann::json frame = frame_previews(i < kept.size() ? kept[i] : again, pixels, width, ranges, object_index);
    frame["frame"] = frames[i].frame;
    previews.push_back(std::move(frame));
  }
  data["frames"] = std::move(previews);
  return data;
}

}  // namespace pace::review
