#pragma once
// The page's speed panel, the same in `pace review` and `pace serve`: the data of `pace speed
// --json` for the page's frames, each object with its colour, and the strobe image with its
// caption — all from one measurement of the scene.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pace/measure/speed_samples.h"
#include "pace/scene/scene.h"

namespace pace::review {

struct SpeedPanel {
  nlohmann::json graph;                       // speed_graph_json(), or null when nothing moves
  std::string note;                           // why there is no graph, when there is none
  std::vector<measure::ObjectSpeed> objects;  // what was measured (the strobe draws them)
};

// Measures every moving object of `scene` at `frames` once. A scene where nothing moves gets a
// note instead of a graph, not an exception.
SpeedPanel measure_speed_panel(const scene::Scene& scene, const std::string& scene_label,
                               const std::vector<int>& frames);

// The caption under the strobe image.
std::string strobe_caption(int strobe_every);

// Renders the strobe image of the panel's objects (an exposure every `strobe_every` frames) to
// `file`. False, and nothing written, when the panel measured nothing.
bool write_strobe(const SpeedPanel& panel, const scene::Scene& scene, int strobe_every,
                  const std::filesystem::path& file);

}  // namespace pace::review
