#include "pace/cli/review_folder.h"

#include <cctype>
#include <span>
#include <stdexcept>
#include <system_error>

#include <fmt/core.h>

#include "pace/cli/plot_sequence.h"
#include "pace/image/atomic_file.h"
#include "pace/image/frame_pattern.h"
#include "pace/image/image_output.h"

namespace pace::cli {
namespace {

namespace fs = std::filesystem;

void copy_atomically(const std::string& source, const std::string& target) {
  std::error_code error;
  const auto size = fs::file_size(source, error);
  if (error) throw std::invalid_argument(fmt::format("{}: {}", source, error.message()));
  std::vector<unsigned char> bytes(size);
  std::FILE* file = std::fopen(source.c_str(), "rb");
  const bool read = file != nullptr && std::fread(bytes.data(), 1, bytes.size(), file) == bytes.size();
  if (file != nullptr) std::fclose(file);
  if (!read) throw std::invalid_argument(fmt::format("{}: cannot be read", source));
  render::write_file_atomically(target, bytes);
}

}  // namespace

std::string ReviewFolder::frame_pattern(const std::string& name, const std::string& extension) const {
  return (directory_ / "frames" / (name + ".####." + extension)).string();
}

std::string ReviewFolder::frame_path(const std::string& name, int frame) const {
  return render::expand_frame_pattern(frame_pattern(name), frame);
}

std::string ReviewFolder::url_of(const fs::path& path) const {
  return path.lexically_relative(directory_).generic_string();
}

void write_display_frame(const std::string& source, const std::string& target, int width, int height) {
  // Read in any case: an unreadable or mis-sized frame is bad input, whatever its format.
  const render::Image image = read_sequence_frame({0, source}, width, height);
  if (render::has_extension(source, ".png")) {
    copy_atomically(source, target);
  } else {
    render::write_image(image, target, {});
  }
}

GoldenComparison compare_with_golden(const ReviewFolder& folder, int frame, const std::string& source,
                                     const std::string& golden, CompareOptions options) {
  GoldenComparison comparison;
  options.difference_path = folder.frame_path("difference", frame);
  options.difference_scale = review_difference_scale;
  options.difference_when_passing = true;
  comparison.report = compare_images(source, golden, options);
  if (!comparison.report.difference_written.empty()) comparison.difference = folder.url_of(options.difference_path);
  if (comparison.report.result != CompareResult::file_error || comparison.report.compared) {
    // The golden frame read: show it too (a frame of another size is shown scaled, and fails).
    const std::string shown = folder.frame_path("golden", frame);
    try {
      write_display_frame(golden, shown, 0, 0);
      comparison.image = folder.url_of(shown);
    } catch (const std::invalid_argument&) {
      // compare_images() already says why this golden frame cannot be used.
    }
  }
  return comparison;
}

void write_review_page(const ReviewFolder& folder, const ReviewPage& page) {
  const std::string html = review_page_html(page);
  render::write_file_atomically(folder.page(),
                                std::span(reinterpret_cast<const unsigned char*>(html.data()), html.size()));
}

std::string file_url(const fs::path& path) {
  const std::string absolute = fs::absolute(path).lexically_normal().generic_string();
  std::string url = "file://";
  for (const unsigned char c : absolute) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '.' || c == '_' || c == '~') {
      url += static_cast<char>(c);
    } else {
      url += fmt::format("%{:02X}", c);
    }
  }
  return url;
}

}  // namespace pace::cli
