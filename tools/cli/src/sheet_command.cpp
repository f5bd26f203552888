// `pace sheet`: a contact sheet — the frames of a sequence in a grid, each labelled with its
// number, so spacing and poses can be read across a whole shot at once (pace/pictures/contact_sheet.h).

#include <memory>
#include <string>

#include "pace/cli/command.h"
#include "pace/pictures/contact_sheet.h"
#include "pace/pictures/picture_limits.h"

namespace pace::cli {
namespace {

struct SheetOptions {
  std::string pattern;
  std::string output;
  std::string frames;
  int columns = 0;     // 0: about square
  int cell_width = 0;  // 0: the frames' own width
};

int run_sheet(const SheetOptions& options) {
  // A malformed pattern or frame list, a missing or unreadable frame: base::InputError, exit 2
  // (run_action). The sheet is written only once every frame is on it; a failed write throws
  // std::runtime_error: exit 1.
  pictures::make_contact_sheet(pictures::list_sequence(options.pattern, options.frames), options.columns,
                               options.cell_width)
      .write(options.output);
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
      ->check(CLI::Range(pictures::min_sheet_cell_width, pictures::max_sheet_cell_width));
  sheet->callback([options, &action] { action = [options] { return run_sheet(*options); }; });
}

}  // namespace pace::cli
