#include "pace/pictures/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/core.h>

#include "pace/base/input_error.h"

namespace pace::pictures {
namespace {

constexpr int gap = 4;  // pixels between cells and around the sheet
const glm::vec3 sheet_background{0.12f, 0.12f, 0.13f};

// A frame scaled to cell_width (keeping its aspect), sRGB-encoded.
Canvas cell_picture(const image::Image& image, int cell_width, int cell_height) {
  Canvas full = Canvas::from_linear(image);
  if (cell_width == image.width) return full;
  return full.resized(cell_width, cell_height);
}

}  // namespace

Canvas make_contact_sheet(const std::vector<SequenceFrame>& frames, int columns, int cell_width) {
  if (frames.empty()) throw base::InputError("a contact sheet needs at least one frame");
  image::Image first = read_sequence_frame(frames.front());
  const int count = static_cast<int>(frames.size());
  if (columns <= 0) columns = static_cast<int>(std::ceil(std::sqrt(count)));
  columns = std::min(columns, count);
  const int rows = (count + columns - 1) / columns;
  const int width = first.width, height = first.height;
  if (cell_width <= 0) cell_width = width;
  const int cell_height = std::max(1, static_cast<int>(std::lround(static_cast<double>(height) * cell_width / width)));
  Canvas sheet(gap + columns * (cell_width + gap), gap + rows * (cell_height + gap), sheet_background);
  const int label_size = std::clamp(cell_height / 8, 10, 24);
  for (int i = 0; i < count; ++i) {
    const int x = gap + (i % columns) * (cell_width + gap);
    const int y = gap + (i / columns) * (cell_height + gap);
    const auto& frame = frames[static_cast<std::size_t>(i)];
    const image::Image image = i == 0 ? std::move(first) : read_sequence_frame(frame, width, height);
    sheet.paste(cell_picture(image, cell_width, cell_height), x, y);
    const std::string label = fmt::format("{}", frame.frame);
    // A dark tab behind the number keeps it readable on any frame.
    const int tab_width = label_size * static_cast<int>(label.size()) * 2 / 3 + 10;
    sheet.fill_rect(x, y, x + tab_width, y + label_size + 8, glm::vec3(0.05f));
    sheet.text(x + 5, y + label_size + 2, label, label_size, glm::vec3(1));
  }
  return sheet;
}

}  // namespace pace::pictures
