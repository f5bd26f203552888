#pragma once
// The speed graph of `pace speed --plot`: speed (scene units per frame) against frame for each
// object, with axes, tick labels and a legend. A series drawn dashed and lighter is the same path
// under another timing (--compare-timing), so the naive mapping's unevenness shows beside it.

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "pace/measure/speed_samples.h"
#include "pace/pictures/plot_canvas.h"

namespace pace::pictures {

struct PlotSeries {
  std::string label;
  glm::vec3 color{0};  // sRGB
  bool dashed = false;
  std::vector<glm::dvec2> points;  // (frame, speed in scene units per frame)
};

// Where data lands on the graph: the plotting area in pixels and the data range it shows.
struct PlotLayout {
  int width = 900, height = 500;                     // pixels
  int left = 80, right = 24, top = 48, bottom = 60;  // margins around the plotting area, pixels
  double x_min = 0, x_max = 1;                       // frames
  double y_min = 0, y_max = 1;                       // speed

  [[nodiscard]] glm::dvec2 to_pixel(glm::dvec2 data) const noexcept;
};

// Round tick values ("nice numbers": 1, 2 or 5 times a power of ten apart) covering [low, high],
// about `count` of them. Empty for an empty or non-finite range.
std::vector<double> nice_ticks(double low, double high, int count);

// One series per object: its speed at every frame (the step to the next frame; on the last, the
// step into it), in the object's colour (darkened if too pale to read on white); `compared` adds lighter dashed ones.
std::vector<PlotSeries> speed_series(const std::vector<measure::ObjectSpeed>& objects,
                                     const std::vector<measure::ObjectSpeed>& compared);

// The data range of every series: x over the frames, y from 0 to a tick above the fastest speed.
PlotLayout plot_layout(const std::vector<PlotSeries>& series, int width, int height);

// `unit` names the speeds' distance on the axis: "scene units", or "pixels" (pace speed --from-frames).
Canvas draw_speed_plot(const std::vector<PlotSeries>& series, const PlotLayout& layout, const std::string& title,
                       const std::string& unit = "scene units");

}  // namespace pace::pictures
