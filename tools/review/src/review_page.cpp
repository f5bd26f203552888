#include "pace/review/review_page.h"

#include <cmath>
#include <stdexcept>
#include <string_view>

#include <fmt/core.h>

#include "pace/image/srgb.h"
#include "pace/measure/speed_report.h"
#include "pace/review/review_assets.h"

namespace pace::review {
namespace {

std::string hex_color(glm::dvec3 linear) {
  const glm::vec3 c(linear);
  return fmt::format("#{:02x}{:02x}{:02x}", image::encode_srgb8(c.r), image::encode_srgb8(c.g),
                     image::encode_srgb8(c.b));
}

// JSON has no infinity: identical images have an infinite PSNR, written as null.
nlohmann::json finite_or_null(double value) { return std::isfinite(value) ? nlohmann::json(value) : nullptr; }

nlohmann::json golden_json(const GoldenComparison& golden) {
  const compare::CompareReport& report = golden.report;
  return {{"image", golden.image},
          {"difference", golden.difference.empty() ? nlohmann::json(nullptr) : nlohmann::json(golden.difference)},
          {"verdict", compare::verdict_name(report.result)},
          {"result", static_cast<int>(report.result)},
          {"error", report.error},
          {"max_error", report.max_error},
          {"mean_error", report.mean_error},
          {"fail_percent", report.fail_percent_observed()},
          {"psnr", finite_or_null(report.psnr)}};
}

nlohmann::json url_or_null(const std::string& url) {
  return url.empty() ? nlohmann::json(nullptr) : nlohmann::json(url);
}

// The page's text with `marker` replaced by `text`; the marker must be there exactly once.
void fill(std::string& page, std::string_view marker, std::string_view text) {
  const std::size_t at = page.find(marker);
  if (at == std::string::npos || page.find(marker, at + 1) != std::string::npos)
    throw std::logic_error(fmt::format("review page template: marker {} not there exactly once", marker));
  page.replace(at, marker.size(), text);
}

// JSON inside <script>: "</script" would end the element and "<!--" can keep it from ending, so
// every '<' (which JSON has only inside strings) is written as the escape \u003c.
std::string script_safe(const std::string& json) {
  std::string text;
  text.reserve(json.size());
  for (const char c : json) {
    if (c == '<')
      text += "\\u003c";
    else
      text += c;
  }
  return text;
}

}  // namespace

nlohmann::json speed_graph_json(const std::string& scene_label, const std::vector<measure::ObjectSpeed>& objects) {
  nlohmann::json speed = measure::speed_json(scene_label, objects);
  for (std::size_t i = 0; i < objects.size(); ++i) speed["objects"][i]["color"] = hex_color(objects[i].color);
  return speed;
}

nlohmann::json review_data(const ReviewPage& page) {
  nlohmann::json frames = nlohmann::json::array();
  for (const ReviewFrame& frame : page.frames) {
    frames.push_back({{"frame", frame.frame},
                      {"image", url_or_null(frame.image)},
                      {"golden", frame.golden ? golden_json(*frame.golden) : nlohmann::json(nullptr)}});
  }
  nlohmann::json golden = nullptr;
  if (page.golden) {
    const compare::CompareOptions& options = page.golden->options;
    golden = {{"pattern", page.golden->pattern},
              {"fail", options.fail_threshold},
              {"fail_percent", options.fail_percent},
              {"hard_fail", options.hard_fail},
              {"difference_scale", review_difference_scale}};
  }
  return {{"title", page.title},
          {"fps", page.rate.fps()},
          {"fps_text", image::format_frame_rate(page.rate)},
          {"width", page.width},
          {"height", page.height},
          {"frames", std::move(frames)},
          {"speed", page.speed},
          {"speed_note", page.speed_note},
          {"strobe", url_or_null(page.strobe)},
          {"strobe_caption", page.strobe_caption},
          {"onion_frames", page.onion_frames},
          {"passes", page.passes},
          {"golden", std::move(golden)},
          {"live", page.live},
          {"editable", page.editable},
          {"retime", page.retime},
          {"source_etag", page.source_etag},
          {"status", page.status},
          {"error", page.error}};
}

nlohmann::json review_state(const ReviewPage& page) {
  nlohmann::json frames = nlohmann::json::array();
  for (const ReviewFrame& frame : page.frames) frames.push_back(url_or_null(frame.image));
  return {{"status", page.status},
          {"error", page.error},
          {"frames", std::move(frames)},
          {"strobe", url_or_null(page.strobe)}};
}

std::string review_page_html(const ReviewPage& page) {
  std::string html(review_asset("index.html"));
  fill(html, "{{review.css}}", review_asset("review.css"));
  fill(html, "{{review.js}}", review_asset("review.js"));
  fill(html, "{{speed_panel.js}}", review_asset("speed_panel.js"));
  fill(html, "{{timing_panel.js}}", review_asset("timing_panel.js"));
  fill(html, "{{pass_picker.js}}", review_asset("pass_picker.js"));
  // Last: the data holds the user's names, which may contain anything, markers included.
  fill(html, "{{data}}", script_safe(review_data(page).dump()));
  return html;
}

}  // namespace pace::review
