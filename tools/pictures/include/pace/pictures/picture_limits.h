#pragma once
// The sizes and rates the picture commands accept (`pace speed --plot`, `pace sheet`, `pace gif`),
// defined once: the options check them, docs/speed.md's table of limits is tested against them.

namespace pace::pictures {

// `pace speed --plot-width` and `--plot-height`, pixels: room for the axes, labels and legend.
inline constexpr int min_plot_width = 200;
inline constexpr int min_plot_height = 150;
inline constexpr int max_plot_side = 8192;

// `pace sheet --cell-width`, pixels.
inline constexpr int min_sheet_cell_width = 8;
inline constexpr int max_sheet_cell_width = 8192;

// `pace gif --fps`: GIF stores delays in hundredths of a second, so one hundredth is the fastest.
inline constexpr double max_gif_fps = 100;

}  // namespace pace::pictures
