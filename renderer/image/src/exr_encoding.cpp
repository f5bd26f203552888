#include "exr_encoding.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include <Imath/half.h>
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
#if defined(__x86_64__)
#include <cpuid.h>
#include <immintrin.h>
#endif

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

// Floats to the bits of halves, rounded to nearest, ties to even (IEEE 754, as Imath and
// OpenImageIO round): eight at a time by the F16C instruction where the processor has it.
#if defined(__x86_64__)
// CPUID leaf 1, ECX bit 29 (bit_F16C): asked directly, since clang 14's __builtin_cpu_supports does
// not know "f16c" (GCC's does).
bool cpu_has_f16c() noexcept {
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  return __get_cpuid(1, &eax, &ebx, &ecx, &edx) != 0 && (ecx & bit_F16C) != 0;
}

__attribute__((target("avx,f16c"))) void halves_by_f16c(const float* floats, std::uint16_t* halves,
                                                        std::size_t count) noexcept {
  std::size_t i = 0;
  for (; i + 8 <= count; i += 8) {
    const __m128i eight = _mm256_cvtps_ph(_mm256_loadu_ps(floats + i), _MM_FROUND_TO_NEAREST_INT);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(halves + i), eight);
  }
  for (; i < count; ++i) halves[i] = Imath::half(floats[i]).bits();
}
#endif

// R, G, B, A as halves, still interleaved: OpenEXR's writer converts no pixel type, so this is the
// one copy of the beauty.
std::vector<std::uint16_t> half_rgba(const Image& image) {
  std::vector<std::uint16_t> halves(image.rgba.size());
#if defined(__x86_64__)
  static const bool has_f16c = __builtin_cpu_supports("avx") && cpu_has_f16c();
  if (has_f16c) {
    halves_by_f16c(image.rgba.data(), halves.data(), halves.size());
    return halves;
  }
#endif
  {
    std::transform(image.rgba.begin(), image.rgba.end(), halves.begin(),
                   [](float value) { return Imath::half(value).bits(); });
  }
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

}  // namespace

std::vector<unsigned char> encode_exr(const Image& image, const OutputMetadata& metadata, ExrCompression compression) {
  start_exr_thread_pool();
  std::vector<unsigned char> bytes;
  try {
    ExrMemoryStream stream(bytes);
    Imf::OutputFile file(stream, exr_header(image, metadata, compression), Imf::globalThreadCount());
    const std::vector<std::uint16_t> rgba = half_rgba(image);
    file.setFrameBuffer(exr_frame_buffer(image, rgba));
    file.writePixels(image.height);
  } catch (const std::exception& e) {
    throw std::runtime_error(e.what());
  }
  return bytes;
}

}  // namespace pace::image
