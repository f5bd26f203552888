#pragma once
// The review page of `pace review` and `pace serve`: what it shows — frames, their golden
// comparisons, the speed data of `pace speed --json` — as the JSON its script reads, and the whole
// self-contained index.html (pace's own HTML, CSS and script, tools/review/page/, with that JSON
// inline, so the page works from file:// with nothing fetched).

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pace/compare/compare.h"
#include "pace/image/frame_rate.h"
#include "pace/measure/speed_samples.h"

namespace pace::review {

// Onion skin: how many frames before and after the current one are faded over it.
inline constexpr int default_onion_frames = 2;
inline constexpr int max_onion_frames = 8;
// Strobe image: an exposure every this many frames.
inline constexpr int default_strobe_every = 4;
// Difference images show |frame − golden| times this.
inline constexpr float review_difference_scale = 10;

struct GoldenComparison {
  std::string image;       // the golden frame as the page shows it (a URL relative to the page)
  std::string difference;  // |frame − golden| × review_difference_scale; empty when none was made
  compare::CompareReport report;
};

struct ReviewFrame {
  int frame = 0;
  std::string image;  // URL relative to the page; empty: not rendered yet (pace serve)
  std::optional<GoldenComparison> golden;
};

struct GoldenSettings {
  std::string pattern;              // as the user gave it
  compare::CompareOptions options;  // the thresholds of the verdicts
};

struct ReviewPage {
  std::string title;
  image::FrameRate rate;  // playback rate
  int width = 0, height = 0;
  std::vector<ReviewFrame> frames;  // ascending
  nlohmann::json speed;             // speed_graph_json(), or null for no graph
  std::string speed_note;           // why there is no graph, when there is none
  std::string strobe;               // URL of the strobe image, or empty
  std::string strobe_caption;
  int onion_frames = default_onion_frames;
  nlohmann::json passes;  // pass_previews_json() of EXR frames with passes, or null: no pass picker
  std::optional<GoldenSettings> golden;
  bool live = false;        // served by `pace serve`: the page follows its event stream
  bool editable = false;    // the timing editor may write (pace serve of a scene file, edits on)
  bool retime = false;      // the timing editor writes retimed copies (pace serve of a glTF asset, edits on)
  std::string source_etag;  // pace serve: the ETag of the scene file this page shows (timing_editor.h)
  std::string status = "ready";
  std::string error;  // the one-line error of the last reload (pace serve)
};

// speed_json() (what `pace speed --json` prints), each object with its colour as "#rrggbb" (sRGB).
nlohmann::json speed_graph_json(const std::string& scene_label, const std::vector<measure::ObjectSpeed>& objects);

// The data the page's script reads (#review-data).
nlohmann::json review_data(const ReviewPage& page);

// The state of a `pace serve` page between reloads: status, error, and the URL of each frame.
nlohmann::json review_state(const ReviewPage& page);

// index.html: the page with its style, script and review_data() inline.
std::string review_page_html(const ReviewPage& page);

}  // namespace pace::review
