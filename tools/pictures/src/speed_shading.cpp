#include "pace/pictures/speed_shading.h"

#include <algorithm>

#include "pace/base/input_error.h"
#include "pace/image/speed_color_map.h"
#include "pace/image/srgb.h"
#include "pace/measure/speed_samples.h"
#include "pace/pictures/plot_canvas.h"
#include "pace/sequence/render_request.h"

namespace pace::pictures {
namespace {

glm::vec3 linear_of(glm::vec3 srgb) noexcept {
  return {image::decode_srgb(srgb.r), image::decode_srgb(srgb.g), image::decode_srgb(srgb.b)};
}

// The legend: the ramp from −50 % (slow) to +50 % (fast) of each object's own mean, on a dark
// panel, about a quarter of the frame wide.
image::Image speed_legend(int frame_width, int frame_height) {
  const int width = std::clamp(frame_width / 4, 24, 240);
  const int bar = std::max(3, width / 16);
  const int text = std::max(6, width / 12);
  const int height = std::min(frame_height, bar + text * 2 + 6);
  Canvas canvas(width, height, glm::vec3(0.12f));
  const int inner = width - 6;
  for (int i = 0; i < inner; ++i)
    canvas.fill_rect(3 + i, 3, 4 + i, 3 + bar, image::speed_ramp(static_cast<double>(i) / std::max(1, inner - 1)));
  const glm::vec3 ink(0.9f);
  const int baseline = std::min(height - 2, 3 + bar + text + 2);
  canvas.text(3, baseline, "-50%", text, ink, TextAlign::left);
  canvas.text(width / 2, baseline, "mean", text, ink, TextAlign::centre);
  canvas.text(width - 3, baseline, "+50%", text, ink, TextAlign::right);
  image::Image legend = image::make_image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) legend.set_pixel(x, y, linear_of(canvas.pixel(x, y)), 1.0f);
  return legend;
}

}  // namespace

sequence::ObjectColors speed_colors(const scene::Scene& scene, const std::vector<int>& frames, int width, int height) {
  // Speeds over the scene's whole range, as `pace speed` measures them by default, so a frame's
  // colour does not depend on which frames are rendered.
  const std::vector<measure::ObjectSpeed> objects = measure::measure_speeds(scene, sequence::scene_frame_range(scene));
  const glm::vec3 grey = linear_of(glm::vec3(speed_shading_grey));
  sequence::ObjectColors colors;
  for (const int frame : frames) {
    std::vector<glm::vec3> per_object(scene.objects.size(), grey);
    for (const measure::ObjectSpeed& object : objects) {
      if (object.summary.still) continue;
      const int index =
          std::clamp(frame - object.samples.front().frame, 0, static_cast<int>(object.samples.size()) - 1);
      per_object[object.object] = linear_of(
          image::relative_speed_color(object.samples[static_cast<std::size_t>(index)].speed, object.summary.mean_step));
    }
    colors.by_frame.emplace(frame, std::move(per_object));
  }
  colors.legend = speed_legend(width, height);
  colors.legend_x = colors.legend_y = std::max(1, std::min(width, height) / 40);
  return colors;
}

}  // namespace pace::pictures
