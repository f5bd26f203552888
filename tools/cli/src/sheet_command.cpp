// `pace sheet`: a contact sheet — the frames of a sequence in a grid, each labelled with its
// number, so spacing and poses can be read across a whole shot at once.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include <fmt/core.h>

#include "pace/cli/command.h"
#include "pace/cli/picture_limits.h"
#include "pace/cli/plot_canvas.h"
#include "pace/cli/plot_sequence.h"

namespace pace::cli {
namespace {

struct SheetOptions {
  std::string pattern;
  std::string output;
  std::string frames;
  int columns = 0;     // 0: about square
  int cell_width = 0;  // 0: the frames' own width
};

constexpr int gap = 4;  // pixels between cells and around the sheet
const glm::vec3 sheet_background{0.12f, 0.12f, 0.13f};

// A frame scaled to cell_width (keeping its aspect), sRGB-encoded.
Canvas cell_picture(const render::Image& image, int cell_width, int cell_height) {
  Canvas full = Canvas::from_linear(image);
  if (cell_width == image.width) return full;
  return full.resized(cell_width, cell_height);
}

int run_sheet(const SheetOptions& options) {
  // A malformed pattern or frame list, a missing or unreadable frame: render::InputError, exit 2
  // (run_action). The sheet is written only once every frame is on it.
  const std::vector<SequenceFrame> frames = list_sequence(options.pattern, options.frames);
  render::Image first = read_sequence_frame(frames.front());
  const int count = static_cast<int>(frames.size());
  const int columns =
      options.columns > 0 ? std::min(options.columns, count) : static_cast<int>(std::ceil(std::sqrt(count)));
  const int rows = (count + columns - 1) / columns;
  const int width = first.width, height = first.height;
  const int cell_width = options.cell_width > 0 ? options.cell_width : width;
  const int cell_height = std::max(1, static_cast<int>(std::lround(static_cast<double>(height) * cell_width / width)));
  Canvas sheet(gap + columns * (cell_width + gap), gap + rows * (cell_height + gap), sheet_background);
  const int label_size = std::clamp(cell_height / 8, 10, 24);
  for (int i = 0; i < count; ++i) {
    const int x = gap + (i % columns) * (cell_width + gap);
    const int y = gap + (i / columns) * (cell_height + gap);
    const render::Image image =
        i == 0 ? std::move(first) : read_sequence_frame(frames[static_cast<std::size_t>(i)], width, height);
    sheet.paste(cell_picture(image, cell_width, cell_height), x, y);
    const std::string label = fmt::format("{}", frames[static_cast<std::size_t>(i)].frame);
    // A dark tab behind the number keeps it readable on any frame.
    const int tab_width = label_size * static_cast<int>(label.size()) * 2 / 3 + 10;
    sheet.fill_rect(x, y, x + tab_width, y + label_size + 8, glm::vec3(0.05f));
    sheet.text(x + 5, y + label_size + 2, label, label_size, glm::vec3(1));
  }
  sheet.write(options.output);  // throws std::runtime_error: exit 1
  return exit_ok;
}

}  // namespace

void add_sheet_command(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<SheetOptions>();
  CLI::App* sheet = app.add_subcommand("sheet", "Put the frames of a sequence in a labelled grid (a contact sheet)");
  sheet->add_option("pattern", options->pattern, "Frame pattern, e.g. out/ball.####.png")->required();
  sheet->add_option("-o,--output", options->output, "The contact sheet image (PNG)")->required();
  sheet->add_option("--columns", options->columns, "Frames per row (default: about square)")
      ->check(CLI::PositiveNumber);
  sheet->add_option("--frames", options->frames, "Frames to show, e.g. 1-48x4 (default: every frame on disk)");
  sheet->add_option("--cell-width", options->cell_width, "Width of each frame on the sheet (default: its own)")
      ->check(CLI::Range(min_sheet_cell_width, max_sheet_cell_width));
  sheet->callback([options, &action] { action = [options] { return run_sheet(*options); }; });
}

}  // namespace pace::cli
