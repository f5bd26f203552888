#include "pace/review/speed_panel.h"

#include <stdexcept>

#include <fmt/core.h>

#include "pace/pictures/strobe_image.h"
#include "pace/review/review_page.h"

namespace pace::review {

SpeedPanel measure_speed_panel(const scene::Scene& scene, const std::string& scene_label,
                               const std::vector<int>& frames) {
  SpeedPanel panel;
  try {
    panel.objects = measure::measure_speeds(scene, frames);
  } catch (const std::invalid_argument& e) {  // nothing moves: the page says so under its graph
    panel.note = fmt::format("no speed graph: {}", e.what());
    return panel;
  }
  panel.graph = speed_graph_json(scene_label, panel.objects);
  return panel;
}

std::string strobe_caption(int strobe_every) {
  return fmt::format(
      "an exposure every {} frames, the path ticked at every frame, coloured by speed "
      "against the mean (blue slow, red fast)",
      strobe_every);
}

bool write_strobe(const SpeedPanel& panel, const scene::Scene& scene, int strobe_every,
                  const std::filesystem::path& file) {
  if (panel.objects.empty()) return false;
  pictures::render_strobe(scene, panel.objects, strobe_every).write(file.string());
  return true;
}

}  // namespace pace::review
