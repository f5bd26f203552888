#pragma once
// A picture to draw on for pace's visual outputs (speed graphs, strobe overlays, contact sheets):
// display-referred sRGB colours in [0, 1], an OpenImageIO ImageBuf underneath, drawn on with
// ImageBufAlgo. Coordinates are pixels, x right and y down from the top-left corner.

#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <glm/glm.hpp>

#include "pace/image/image.h"
#include "pace/image/speed_color_map.h"

namespace pace::pictures {

// OpenImageIO finds no default font on Debian; pace names one explicitly.
inline constexpr const char* plot_font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// The colour ramp for x in [0, 1]: blue, cyan, green, yellow, red — slow to fast (sRGB), defined
// in pace_image beside the frames `pace render --shading speed` colours with it.
using image::speed_ramp;

enum class TextAlign { left, centre, right };

class Canvas {
 public:
  // Throws std::invalid_argument unless both sides are positive.
  Canvas(int width, int height, glm::vec3 background);
  // A rendered frame, sRGB-encoded for display.
  static Canvas from_linear(const image::Image& image);

  [[nodiscard]] int width() const noexcept { return width_; }
  [[nodiscard]] int height() const noexcept { return height_; }

  void fill_rect(int x0, int y0, int x1, int y1, glm::vec3 color);  // [x0, x1) x [y0, y1)
  void outline_rect(int x0, int y0, int x1, int y1, glm::vec3 color);
  // A straight line; thickness in pixels (1, 2, 3, ...).
  void line(glm::dvec2 a, glm::dvec2 b, glm::vec3 color, int thickness = 1);
  // Through every point; dashed: `dash` pixels drawn, then `gap` pixels left, continuing along.
  void polyline(const std::vector<glm::dvec2>& points, glm::vec3 color, int thickness = 1, bool dashed = false,
                double dash = 9, double gap = 6);
  void disc(glm::dvec2 centre, double radius, glm::vec3 color);
  // Text with its baseline at y; x is its left edge, centre or right edge per `align`.
  void text(int x, int y, const std::string& text, int size, glm::vec3 color, TextAlign align = TextAlign::left);
  // A filtered resize to width x height (throws std::invalid_argument unless both are positive).
  [[nodiscard]] Canvas resized(int width, int height) const;
  // Copies `other` with its top-left corner at (x, y), clipped to this canvas.
  void paste(const Canvas& other, int x, int y);

  // The colour at pixel (x, y), no bounds check.
  [[nodiscard]] glm::vec3 pixel(int x, int y) const;

  // Writes as 8-bit (PNG, or any format from the extension), creating missing directories.
  // Throws std::runtime_error with OpenImageIO's message.
  void write(const std::string& path) const;

 private:
  int width_;
  int height_;
  OIIO::ImageBuf buffer_;
};

}  // namespace pace::pictures
