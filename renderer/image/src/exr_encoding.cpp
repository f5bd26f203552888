#include "exr_encoding.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfRationalAttribute.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>
#include <OpenEXR/ImfVecAttribute.h>
#include <OpenEXR/ImfVersion.h>

#include "exr_scanline_chunks.h"
#include "half_floats.h"
#include "image_attributes.h"
#include "pace/image/frame_rate.h"

namespace pace::image {
namespace {

// An OpenEXR output stream into memory: OpenEXR seeks back to write the line-block offsets.
class ExrMemoryStream final : public Imf::OStream {
 public:
  explicit ExrMemoryStream(std::vector<unsigned char>& bytes) : Imf::OStream("memory"), bytes_(bytes) {}
  void write(const char c[], int n) override {
    const std::size_t end = position_ + static_cast<std::size_t>(n);
    if (end > bytes_.size()) bytes_.resize(end);
    std::memcpy(bytes_.data() + position_, c, static_cast<std::size_t>(n));
    position_ = end;
  }
  uint64_t tellp() override { return position_; }
  void seekp(uint64_t position) override { position_ = static_cast<std::size_t>(position); }

 private:
  std::vector<unsigned char>& bytes_;
  std::size_t position_ = 0;
};

Imf::Compression imf_compression(ExrCompression compression) noexcept {
  switch (compression) {
    case ExrCompression::none: return Imf::NO_COMPRESSION;
    case ExrCompression::zip: return Imf::ZIP_COMPRESSION;
    case ExrCompression::zips: return Imf::ZIPS_COMPRESSION;
    case ExrCompression::piz: return Imf::PIZ_COMPRESSION;
    case ExrCompression::rle: return Imf::RLE_COMPRESSION;
    case ExrCompression::pxr24: return Imf::PXR24_COMPRESSION;
    case ExrCompression::b44: return Imf::B44_COMPRESSION;
    case ExrCompression::dwaa: return Imf::DWAA_COMPRESSION;
  }
  return Imf::ZIP_COMPRESSION;
}

// OpenEXR's pool compresses line blocks side by side: one worker a core, set once a process.
void start_exr_thread_pool() {
  static std::once_flag started;
  std::call_once(
      started, [] { Imf::setGlobalThreadCount(static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))); });
}

Imf::Header exr_header(const Image& image, const OutputMetadata& metadata, ExrCompression compression) {
  // Display and data window (0, 0)-(width-1, height-1), pixel aspect 1, increasing y.
  Imf::Header header(image.width, image.height);
  header.compression() = imf_compression(compression);
  // The DWA level (OpenEXR's default, 45) named in the header, as OpenImageIO names it.
  if (compression == ExrCompression::dwaa)
    header.insert("dwaCompressionLevel", Imf::FloatAttribute(header.dwaCompressionLevel()));
  for (const char* name : {"R", "G", "B", "A"}) header.channels().insert(name, Imf::Channel(Imf::HALF));
  for (const std::string& name : image.aov_names) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
  Imf::addCapDate(header, fixed_date_time);
  const FrameRate rate = frame_rate_from_fps(metadata.fps);
  header.insert(frames_per_second_attribute,
                Imf::RationalAttribute(Imf::Rational(rate.numerator, static_cast<unsigned int>(rate.denominator))));
  header.insert(frame_attribute, Imf::IntAttribute(metadata.frame));
  header.insert(scene_file_attribute, Imf::StringAttribute(metadata.scene_file));
  header.insert(background_attribute,
                Imf::V3fAttribute(Imath::V3f(image.background.r, image.background.g, image.background.b)));
  for (const auto& [name, value] : image.aov_attributes) header.insert(name, Imf::StringAttribute(value));
  return header;
}

// R, G, B, A as halves, still interleaved: OpenEXR's writer converts no pixel type, so this is the
// one copy of the beauty.
std::vector<std::uint16_t> half_rgba(const Image& image) {
  std::vector<std::uint16_t> halves(image.rgba.size());
  floats_to_halves(image.rgba.data(), halves.data(), halves.size());
  return halves;
}

// Slices straight into the interleaved pixels: the halves of R, G, B, A and the passes' floats.
Imf::FrameBuffer exr_frame_buffer(const Image& image, const std::vector<std::uint16_t>& rgba) {
  Imf::FrameBuffer frame;
  const std::size_t width = static_cast<std::size_t>(image.width);
  const auto add = [&](const std::string& name, Imf::PixelType type, const void* first, std::size_t stride) {
    frame.insert(name, Imf::Slice(type, static_cast<char*>(const_cast<void*>(first)), stride, stride * width));
  };
  const char* const rgba_names[] = {"R", "G", "B", "A"};
  for (std::size_t c = 0; c < Image::channels; ++c)
    add(rgba_names[c], Imf::HALF, rgba.data() + c, Image::channels * sizeof(std::uint16_t));
  const std::size_t passes = image.aov_names.size();
  for (std::size_t c = 0; c < passes; ++c)
    add(image.aov_names[c], Imf::FLOAT, image.aovs.data() + c, passes * sizeof(float));
  return frame;
}

// The lossless compressions whose chunks pace packs and compresses itself (exr_scanline_chunks.h);
// piz, rle and the lossy ones stay with OpenEXR's compressors.
std::optional<ExrChunkCoding> own_chunk_coding(ExrCompression compression) noexcept {
  switch (compression) {
    case ExrCompression::none: return ExrChunkCoding::none;
    case ExrCompression::zip: return ExrChunkCoding::zip;
    case ExrCompression::zips: return ExrChunkCoding::zips;
    default: return std::nullopt;
  }
}

// Names of 32 characters or more (attributes, their types, channels) need the version's long-names
// flag, as OpenEXR sets it.
bool uses_long_names(const Imf::Header& header) noexcept {
  for (auto i = header.begin(); i != header.end(); ++i)
    if (std::strlen(i.name()) >= 32 || std::strlen(i.attribute().typeName()) >= 32) return true;
  for (auto i = header.channels().begin(); i != header.channels().end(); ++i)
    if (std::strlen(i.name()) >= 32) return true;
  return false;
}

// The file's channels in its order (sorted by name), each pointing at the image's floats.
ExrScanlines scanlines_of(const Image& image, const Imf::Header& header, ExrChunkCoding coding) {
  ExrScanlines scanlines{image.width, image.height, {}, coding};
  const std::string_view rgba_names = "RGBA";
  for (auto i = header.channels().begin(); i != header.channels().end(); ++i) {
    const std::string_view name = i.name();
    if (name.size() == 1 && rgba_names.find(name[0]) != std::string_view::npos) {
      scanlines.channels.push_back({image.rgba.data() + rgba_names.find(name[0]), Image::channels, true});
      continue;
    }
    const auto pass = std::find(image.aov_names.begin(), image.aov_names.end(), name);
    scanlines.channels.push_back({image.aovs.data() + (pass - image.aov_names.begin()), image.aov_names.size(), false});
  }
  return scanlines;
}

// Magic number, version field, header, then the offset table and chunks, as OpenEXR's OutputFile
// lays out a single-part scanline file.
void write_own_chunks(const Image& image, const Imf::Header& header, ExrChunkCoding coding,
                      std::vector<unsigned char>& bytes) {
  header.sanityCheck();
  ExrMemoryStream stream(bytes);
  const std::int32_t magic_and_version[2] = {Imf::MAGIC,
                                             Imf::EXR_VERSION | (uses_long_names(header) ? Imf::LONG_NAMES_FLAG : 0)};
  stream.write(reinterpret_cast<const char*>(magic_and_version), sizeof(magic_and_version));
  header.writeTo(stream);
  append_scanline_chunks(scanlines_of(image, header, coding), bytes);
}

}  // namespace

std::vector<unsigned char> encode_exr(const Image& image, const OutputMetadata& metadata, ExrCompression compression) {
  start_exr_thread_pool();
  std::vector<unsigned char> bytes;
  try {
    const Imf::Header header = exr_header(image, metadata, compression);
    if (const std::optional<ExrChunkCoding> coding = own_chunk_coding(compression)) {
      write_own_chunks(image, header, *coding, bytes);
      return bytes;
    }
    ExrMemoryStream stream(bytes);
    Imf::OutputFile file(stream, header, Imf::globalThreadCount());
    const std::vector<std::uint16_t> rgba = half_rgba(image);
    file.setFrameBuffer(exr_frame_buffer(image, rgba));
    file.writePixels(image.height);
  } catch (const std::exception& e) {
    throw std::runtime_error(e.what());
  }
  return bytes;
}

}  // namespace pace::image
