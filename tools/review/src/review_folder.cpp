#include "pace/review/review_folder.h"

#include <cctype>
#include <span>
#include <stdexcept>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <fmt/core.h>

#include "pace/base/atomic_file.h"
#include "pace/image/frame_pattern.h"
#include "pace/image/image_output.h"
#include "pace/pictures/plot_sequence.h"

namespace pace::review {

namespace fs = std::filesystem;

std::string ReviewFolder::frame_pattern(const std::string& name, const std::string& extension) const {
  return (directory_ / "frames" / (name + ".####." + extension)).string();
}

std::string ReviewFolder::frame_path(const std::string& name, int frame) const {
  return image::expand_frame_pattern(frame_pattern(name), frame);
}

std::string ReviewFolder::url_of(const fs::path& path) const {
  return path.lexically_relative(directory_).generic_string();
}

void write_display_frame(const std::string& source, const std::string& target, int width, int height) {
  // RGB is the frame as seen (a PNG's straight colour is put back over its background); shown
  // opaque, as `pace sheet` and `pace gif` show frames.
  image::Image image = pictures::read_sequence_frame({0, source}, width, height);
  for (std::size_t at = image::Image::channels - 1; at < image.rgba.size(); at += image::Image::channels)
    image.rgba[at] = 1.0f;
  image::write_image(image, target, {});
}

bool write_display_difference(const std::string& a, const std::string& b, const std::string& target) {
  OIIO::ImageBuf first(a), second(b);
  if (!first.read() || !second.read() || first.spec().width != second.spec().width ||
      first.spec().height != second.spec().height)
    return false;
  // RGB only: a PNG with an alpha of 0 (no difference in coverage) would hide the colours.
  const int rgb[] = {0, 1, 2};
  const OIIO::ImageBuf difference =
      OIIO::ImageBufAlgo::mul(OIIO::ImageBufAlgo::absdiff(OIIO::ImageBufAlgo::channels(first, 3, rgb),
                                                          OIIO::ImageBufAlgo::channels(second, 3, rgb)),
                              review_difference_scale);
  base::AtomicFile file(target);
  if (!difference.write(file.temporary().string(), OIIO::TypeDesc::UINT8, "png")) return false;
  file.commit();
  return true;
}

GoldenComparison compare_with_golden(const ReviewFolder& folder, int frame, const std::string& source,
                                     const std::string& golden, const compare::CompareOptions& options) {
  GoldenComparison comparison;
  comparison.report = compare::compare_images(source, golden, options);
  if (comparison.report.result == compare::CompareResult::file_error && !comparison.report.compared) return comparison;
  // The golden frame read: show it too (a frame of another size is shown scaled, and fails).
  const std::string shown = folder.frame_path("golden", frame);
  try {
    write_display_frame(golden, shown, 0, 0);
  } catch (const std::invalid_argument&) {
    return comparison;  // compare_images() already says why this golden frame cannot be used
  }
  comparison.image = folder.url_of(shown);
  const std::string difference = folder.frame_path("difference", frame);
  if (write_display_difference(folder.frame_path("frame", frame), shown, difference))
    comparison.difference = folder.url_of(difference);
  return comparison;
}

void write_review_page(const ReviewFolder& folder, const ReviewPage& page) {
  const std::string html = review_page_html(page);
  base::write_file_atomically(folder.page(),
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

}  // namespace pace::review
