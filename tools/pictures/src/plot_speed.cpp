#include "pace/pictures/plot_speed.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/core.h>

#include "pace/image/srgb.h"

namespace pace::pictures {
namespace {

const glm::vec3 white{1, 1, 1};
const glm::vec3 ink{0.1f, 0.1f, 0.12f};
const glm::vec3 grid{0.88f, 0.88f, 0.9f};

double nice_step(double range, int count) {
  const double raw = range / std::max(count, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / magnitude;
  const double nice = fraction < 1.5 ? 1 : fraction < 3.5 ? 2 : fraction < 7.5 ? 5 : 10;
  return nice * magnitude;
}

std::string tick_label(double value, double step) {
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  return fmt::format("{:.{}f}", std::abs(value) < step * 1e-6 ? 0.0 : value, decimals);
}

// Readable on white: pale colours are darkened until their luminance is at most 0.7.
glm::vec3 readable(glm::vec3 srgb) noexcept {
  const float luminance = 0.2126f * srgb.r + 0.7152f * srgb.g + 0.0722f * srgb.b;
  return luminance > 0.7f ? srgb * (0.7f / luminance) : srgb;
}

}  // namespace

glm::dvec2 PlotLayout::to_pixel(glm::dvec2 data) const noexcept {
  const double plot_width = width - left - right;
  const double plot_height = height - top - bottom;
  const double x_span = x_max > x_min ? x_max - x_min : 1;
  const double y_span = y_max > y_min ? y_max - y_min : 1;
  return {left + (data.x - x_min) / x_span * plot_width, top + (y_max - data.y) / y_span * plot_height};
}

std::vector<double> nice_ticks(double low, double high, int count) {
  if (!std::isfinite(low) || !std::isfinite(high) || !(high > low)) return {};
  const double step = nice_step(high - low, count);
  std::vector<double> ticks;
  for (double tick = std::ceil(low / step - 1e-9) * step; tick <= high + step * 1e-9; tick += step)
    ticks.push_back(tick);
  return ticks;
}

std::vector<PlotSeries> speed_series(const std::vector<measure::ObjectSpeed>& objects,
                                     const std::vector<measure::ObjectSpeed>& compared) {
  std::vector<PlotSeries> series;
  auto add = [&](const measure::ObjectSpeed& object, bool dashed) {
    PlotSeries s;
    const glm::vec3 color = readable(image::encode_srgb(glm::vec3(object.color)));
    s.color = dashed ? color * 0.55f + white * 0.45f : color;
    s.dashed = dashed;
    s.label = fmt::format("{} ({})", object.name, object.timing);
    for (const measure::SpeedSample& sample : object.samples)
      s.points.push_back({static_cast<double>(sample.frame), sample.speed});
    series.push_back(std::move(s));
  };
  for (const measure::ObjectSpeed& object : objects) add(object, false);
  for (const measure::ObjectSpeed& object : compared) add(object, true);
  return series;
}

PlotLayout plot_layout(const std::vector<PlotSeries>& series, int width, int height) {
  PlotLayout layout;
  layout.width = width;
  layout.height = height;
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min, y_max = 0;
  for (const PlotSeries& s : series)
    for (const glm::dvec2 p : s.points) {
      x_min = std::min(x_min, p.x);
      x_max = std::max(x_max, p.x);
      if (std::isfinite(p.y)) y_max = std::max(y_max, p.y);
    }
  if (!std::isfinite(x_min)) x_min = 0, x_max = 1;
  if (!(x_max > x_min)) x_max = x_min + 1;
  layout.x_min = x_min;
  layout.x_max = x_max;
  const double top = y_max > 0 ? y_max * 1.08 : 1;
  layout.y_max = std::ceil(top / nice_step(top, 5) - 1e-9) * nice_step(top, 5);
  return layout;
}

Canvas draw_speed_plot(const std::vector<PlotSeries>& series, const PlotLayout& layout, const std::string& title,
                       const std::string& unit) {
  Canvas canvas(layout.width, layout.height, white);
  const int x0 = layout.left, x1 = layout.width - layout.right;
  const int y0 = layout.top, y1 = layout.height - layout.bottom;

  // Grid and tick labels first, so data lines lie on top.
  const std::vector<double> y_ticks = nice_ticks(layout.y_min, layout.y_max, 5);
  const double y_step = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : 1;
  for (const double tick : y_ticks) {
    const double py = layout.to_pixel({layout.x_min, tick}).y;
    canvas.line({x0, py}, {x1, py}, grid);
    canvas.line({x0 - 5, py}, {x0, py}, ink);
    canvas.text(x0 - 8, static_cast<int>(py) + 5, tick_label(tick, y_step), 13, ink, TextAlign::right);
  }
  const std::vector<double> x_ticks = nice_ticks(layout.x_min, layout.x_max, 10);
  const double x_step = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1;
  for (const double tick : x_ticks) {
    const double px = layout.to_pixel({tick, layout.y_min}).x;
    canvas.line({px, y0}, {px, y1}, grid);
    canvas.line({px, y1}, {px, y1 + 5}, ink);
    canvas.text(static_cast<int>(px), y1 + 20, tick_label(tick, std::max(x_step, 1.0)), 13, ink, TextAlign::centre);
  }
  canvas.line({x0, y0}, {x0, y1}, ink);
  canvas.line({x0, y1}, {x1, y1}, ink);
  canvas.text((x0 + x1) / 2, layout.height - 14, "frame", 14, ink, TextAlign::centre);
  canvas.text(8, y0 - 14, fmt::format("speed ({} per frame)", unit), 14, ink);
  canvas.text((x0 + x1) / 2, 22, title, 16, ink, TextAlign::centre);

  for (const PlotSeries& s : series) {
    std::vector<glm::dvec2> pixels;
    for (const glm::dvec2 p : s.points) pixels.push_back(layout.to_pixel(p));
    canvas.polyline(pixels, s.color, 2, s.dashed);
    if (!s.dashed)
      for (const glm::dvec2 p : pixels) canvas.disc(p, 2.5, s.color);
  }

  // Legend: top right inside the plotting area, one line per series.
  const int row = 20, swatch = 28;
  int legend_width = 0;
  for (const PlotSeries& s : series) legend_width = std::max(legend_width, 8 * static_cast<int>(s.label.size()));
  const int lx = x1 - legend_width - swatch - 24, ly = y0 + 8;
  canvas.fill_rect(lx, ly, x1 - 8, ly + row * static_cast<int>(series.size()) + 8, white);
  canvas.outline_rect(lx, ly, x1 - 8, ly + row * static_cast<int>(series.size()) + 8, grid * 0.8f);
  for (std::size_t i = 0; i < series.size(); ++i) {
    const double y = ly + 14 + row * static_cast<double>(i);
    canvas.polyline({{lx + 6.0, y}, {lx + 6.0 + swatch, y}}, series[i].color, 2, series[i].dashed, 6, 4);
    canvas.text(lx + swatch + 12, static_cast<int>(y) + 5, series[i].label, 13, ink);
  }
  return canvas;
}

}  // namespace pace::pictures
