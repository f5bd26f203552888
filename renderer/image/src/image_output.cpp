#include "pace/image/image_output.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <fmt/core.h>

#include "exr_encoding.h"
#include "image_attributes.h"
#include "pace/base/atomic_file.h"
#include "png_encoding.h"

namespace pace::image {
namespace {

namespace fs = std::filesystem;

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
  try {
    encoded = format == FileFormat::exr ? encode_exr(image, metadata, compression) : encode_png(image, metadata);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(fmt::format("{}: {}", path, e.what()));
  }
  base::write_file_atomically(path, encoded);
}

}  // namespace pace::image
