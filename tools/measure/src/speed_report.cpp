#include "pace/measure/speed_report.h"

#include <fmt/core.h>

#include "pace/measure/frame_matte_speed.h"
#include "pace/measure/still_objects.h"

namespace pace::measure {
namespace {

nlohmann::json screen_json(const SpeedSample& sample) {
  if (!sample.screen) return nullptr;
  return {sample.screen->x, sample.screen->y};
}

}  // namespace

nlohmann::json speed_json(const std::string& scene_file, const std::vector<ObjectSpeed>& objects) {
  nlohmann::json result = {{"scene", scene_file}, {"objects", nlohmann::json::array()}};
  for (const ObjectSpeed& object : objects) {
    nlohmann::json frames = nlohmann::json::array();
    for (const SpeedSample& sample : object.samples) {
      nlohmann::json frame = {{"frame", sample.frame},
                              {"time", sample.time},
                              {"u", sample.u},
                              {"s", sample.s},
                              {"position", {sample.position.x, sample.position.y, sample.position.z}},
                              {"speed", sample.speed},
                              {"step", sample.step},
                              {"screen", screen_json(sample)},
                              {"screen_step", sample.screen_step}};
      if (sample.rotation)
        frame["rotation"] = {sample.rotation->x, sample.rotation->y, sample.rotation->z, sample.rotation->w};
      if (!sample.weights.empty()) frame["weights"] = sample.weights;
      frames.push_back(std::move(frame));
    }
    const SpeedSummary& summary = object.summary;
    result["objects"].push_back({{"name", object.name},
                                 {"timing", object.timing},
                                 {"steps", object.timing == from_frames_timing ? "screen-distance"
                                           : object.has_parent                 ? "world-distance"
                                                                               : "arc-length"},
                                 {"length", object.length},
                                 {"frames", std::move(frames)},
                                 {"summary",
                                  {{"mean_step", summary.mean_step},
                                   {"cv", summary.cv},
                                   {"still", summary.still},
                                   {"max_deviation", summary.max_deviation},
                                   {"max_deviation_frames", {summary.max_deviation_from, summary.max_deviation_to}}}}});
  }
  return result;
}

std::string speed_csv(const std::vector<ObjectSpeed>& objects) {
  std::string text = "object,frame,time,u,s,x,y,z,speed,step,screen_x,screen_y,screen_step\n";
  for (const ObjectSpeed& object : objects) {
    for (const SpeedSample& sample : object.samples) {
      const std::string screen =
          sample.screen ? fmt::format("{:.6g},{:.6g}", sample.screen->x, sample.screen->y) : std::string(",");
      text += fmt::format("{},{},{:.6g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{},{:.6g}\n", object.name,
                          sample.frame, sample.time, sample.u, sample.s, sample.position.x, sample.position.y,
                          sample.position.z, sample.speed, sample.step, screen, sample.screen_step);
    }
  }
  return text;
}

std::string speed_table(const std::string& scene_file, const std::vector<ObjectSpeed>& objects) {
  std::string text = fmt::format("scene {}\n", scene_file);
  for (const ObjectSpeed& object : objects) {
    text += fmt::format("\n{} ({} timing, path length {:.6g}{})\n", object.name, object.timing, object.length,
                        object.timing == from_frames_timing ? ", steps are screen distances in pixels"
                        : !object.has_parent                ? ""
                        : object.timing == "asset"          ? ", steps are world distances"
                                                            : ", steps are world distances: it has a parent");
    text += fmt::format("{:>6} {:>8} {:>9} {:>10} {:>26} {:>10} {:>18} {:>8}\n", "frame", "time/s", "u", "s",
                        "position", "speed", "screen/px", "step/px");
    for (const SpeedSample& sample : object.samples) {
      const std::string position =
          fmt::format("{:.3f} {:.3f} {:.3f}", sample.position.x, sample.position.y, sample.position.z);
      const std::string screen =
          sample.screen ? fmt::format("{:.1f} {:.1f}", sample.screen->x, sample.screen->y) : std::string("behind");
      text += fmt::format("{:>6} {:>8.4f} {:>9.5f} {:>10.5f} {:>26} {:>10.6f} {:>18} {:>8.2f}\n", sample.frame,
                          sample.time, sample.u, sample.s, position, sample.speed, screen, sample.screen_step);
    }
    const SpeedSummary& summary = object.summary;
    if (summary.still) {
      text += fmt::format("summary: still (path length {:.3g}, under {:g} of the scene's extent): no cv\n",
                          object.length, still_length_fraction);
      continue;
    }
    text += fmt::format(
        "summary: mean step {:.6g} per frame, coefficient of variation {:.3g}, largest deviation {:.2f}% "
        "(frames {}-{})\n",
        summary.mean_step, summary.cv, 100 * summary.max_deviation, summary.max_deviation_from,
        summary.max_deviation_to);
  }
  return text;
}

}  // namespace pace::measure
