#pragma once
// `pace speed`'s numbers as text: a readable table, JSON (nlohmann_json) or CSV.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pace/measure/speed_samples.h"

namespace pace::measure {

// {"scene": ..., "objects": [{"name", "timing", "length", "frames": [{"frame", "time", "u", "s",
// "position", "speed", "step", "screen", "screen_step"}], "summary": {"mean_step", "cv",
// "max_deviation", "max_deviation_frames"}}]}; "screen" is null for a point behind the camera.
nlohmann::json speed_json(const std::string& scene_file, const std::vector<ObjectSpeed>& objects);

// One header line, then one line per object and frame.
std::string speed_csv(const std::vector<ObjectSpeed>& objects);

// Per object: a header, a column-aligned table of frames, and the summary.
std::string speed_table(const std::string& scene_file, const std::vector<ObjectSpeed>& objects);

}  // namespace pace::measure
