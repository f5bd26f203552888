#include "pace/pictures/plot_canvas.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <OpenImageIO/imagebufalgo.h>
#include <fmt/core.h>

#include "pace/image/srgb.h"

namespace pace::pictures {
namespace {

std::array<float, 3> channels(glm::vec3 color) noexcept { return {color.r, color.g, color.b}; }

int round_to_int(double x) noexcept { return static_cast<int>(std::lround(x)); }

}  // namespace

Canvas::Canvas(int width, int height, glm::vec3 background) : width_(width), height_(height) {
  if (width < 1 || height < 1)
    throw std::invalid_argument(fmt::format("canvas size {}x{}: expected positive sides", width, height));
  buffer_.reset(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT));
  OIIO::ImageBufAlgo::fill(buffer_, channels(background));
}

Canvas Canvas::from_linear(const image::Image& image) {
  Canvas canvas(image.width, image.height, glm::vec3(0));
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto value = channels(image::encode_srgb(image.pixel(x, y)));
      canvas.buffer_.setpixel(x, y, value.data(), 3);
    }
  return canvas;
}

void Canvas::fill_rect(int x0, int y0, int x1, int y1, glm::vec3 color) {
  // ImageBufAlgo::fill writes wherever the ROI says: keep it on the canvas (a small one, e.g. the
  // strobe image of a 64x32 render, is smaller than the key drawn on it).
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, width_);
  y1 = std::min(y1, height_);
  if (x1 <= x0 || y1 <= y0) return;
  OIIO::ImageBufAlgo::fill(buffer_, channels(color), OIIO::ROI(x0, x1, y0, y1, 0, 1, 0, 3));
}

void Canvas::outline_rect(int x0, int y0, int x1, int y1, glm::vec3 color) {
  OIIO::ImageBufAlgo::render_box(buffer_, x0, y0, x1 - 1, y1 - 1, channels(color), false);
}

void Canvas::line(glm::dvec2 a, glm::dvec2 b, glm::vec3 color, int thickness) {
  const auto value = channels(color);
  // A thick line is the thin one drawn again, shifted across its direction.
  const glm::dvec2 along = b - a;
  const bool steep = std::abs(along.y) > std::abs(along.x);
  const int half = (std::max(thickness, 1) - 1) / 2;
  const int extra = (std::max(thickness, 1) - 1) % 2;
  for (int offset = -half; offset <= half + extra; ++offset) {
    const int dx = steep ? offset : 0;
    const int dy = steep ? 0 : offset;
    OIIO::ImageBufAlgo::render_line(buffer_, round_to_int(a.x) + dx, round_to_int(a.y) + dy, round_to_int(b.x) + dx,
                                    round_to_int(b.y) + dy, value);
  }
}

void Canvas::polyline(const std::vector<glm::dvec2>& points, glm::vec3 color, int thickness, bool dashed, double dash,
                      double gap) {
  if (!dashed) {
    for (std::size_t i = 0; i + 1 < points.size(); ++i) line(points[i], points[i + 1], color, thickness);
    return;
  }
  const double period = dash + gap;
  double phase = 0;  // distance along the dash pattern where the current segment starts
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const glm::dvec2 a = points[i], b = points[i + 1];
    const double length = glm::distance(a, b);
    double at = 0;
    while (at < length) {
      const double in_period = std::fmod(phase + at, period);
      const bool drawing = in_period < dash;
      const double run = std::min(length - at, drawing ? dash - in_period : period - in_period);
      if (drawing && length > 0)
        line(a + (b - a) * (at / length), a + (b - a) * ((at + run) / length), color, thickness);
      at += std::max(run, 1e-9);
    }
    phase = std::fmod(phase + length, period);
  }
}

void Canvas::disc(glm::dvec2 centre, double radius, glm::vec3 color) {
  const auto value = channels(color);
  const int x0 = std::max(0, static_cast<int>(std::floor(centre.x - radius)));
  const int x1 = std::min(width_ - 1, static_cast<int>(std::ceil(centre.x + radius)));
  const int y0 = std::max(0, static_cast<int>(std::floor(centre.y - radius)));
  const int y1 = std::min(height_ - 1, static_cast<int>(std::ceil(centre.y + radius)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      if (glm::distance(glm::dvec2(x + 0.5, y + 0.5), centre) <= radius) buffer_.setpixel(x, y, value.data(), 3);
}

void Canvas::text(int x, int y, const std::string& text, int size, glm::vec3 color, TextAlign align) {
  const OIIO::ImageBufAlgo::TextAlignX alignx = align == TextAlign::left     ? OIIO::ImageBufAlgo::TextAlignX::Left
                                                : align == TextAlign::centre ? OIIO::ImageBufAlgo::TextAlignX::Center
                                                                             : OIIO::ImageBufAlgo::TextAlignX::Right;
  // OpenImageIO 2.4's render_text aborts on text that reaches past the image's edge (a small
  // canvas); such text is left out.
  OIIO::ROI box = OIIO::ImageBufAlgo::text_size(text, size, plot_font);
  if (!box.defined()) return;
  const int shift = align == TextAlign::left ? 0 : align == TextAlign::centre ? -box.width() / 2 : -box.width();
  if (x + shift + box.xbegin < 0 || x + shift + box.xend > width_ || y + box.ybegin < 0 || y + box.yend > height_)
    return;
  OIIO::ImageBufAlgo::render_text(buffer_, x, y, text, size, plot_font, channels(color), alignx);
}

void Canvas::paste(const Canvas& other, int x, int y) { OIIO::ImageBufAlgo::paste(buffer_, x, y, 0, 0, other.buffer_); }

Canvas Canvas::resized(int width, int height) const {
  Canvas result(width, height, glm::vec3(0));
  OIIO::ImageBufAlgo::resize(result.buffer_, buffer_);
  return result;
}

glm::vec3 Canvas::pixel(int x, int y) const {
  std::array<float, 3> value{};
  buffer_.getpixel(x, y, value.data(), 3);
  return {value[0], value[1], value[2]};
}

void Canvas::write(const std::string& path) const {
  const std::filesystem::path directory = std::filesystem::path(path).parent_path();
  if (!directory.empty()) std::filesystem::create_directories(directory);
  OIIO::ImageBuf out = buffer_.copy(OIIO::TypeDesc::UINT8);
  if (!out.write(path)) throw std::runtime_error(fmt::format("{}: {}", path, out.geterror()));
}

}  // namespace pace::pictures
