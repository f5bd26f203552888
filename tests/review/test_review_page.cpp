// The review page as pace writes it: its own files and the data inline and nothing else, the data
// escaped so that no name can end the script early, file:// URLs, the colours of the graph.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "pace/review/review_assets.h"
#include "pace/review/review_folder.h"
#include "pace/review/review_page.h"

using namespace pace::review;
using namespace pace::measure;
using namespace pace::compare;
using namespace pace;

namespace {

// The text between `id="review-data">` and the next "</script>".
std::string inline_data(const std::string& html) {
  const std::string opening = "id=\"review-data\">";
  const std::size_t start = html.find(opening);
  REQUIRE(start != std::string::npos);
  const std::size_t end = html.find("</script>", start);
  REQUIRE(end != std::string::npos);
  return html.substr(start + opening.size(), end - start - opening.size());
}

ReviewPage two_frame_page(const std::string& title) {
  ReviewPage page;
  page.title = title;
  page.rate = {24000, 1001};
  page.width = 4;
  page.height = 2;
  page.frames = {{1, "frames/frame.0001.png", std::nullopt}, {2, "frames/frame.0002.png", std::nullopt}};
  return page;
}

}  // namespace

TEST_CASE("the page's own files are built into pace", "[review]") {
  for (const char* name :
       {"index.html", "review.css", "review.js", "speed_panel.js", "timing_panel.js", "pass_picker.js"}) {
    INFO(name);
    CHECK(review_asset(name).size() > 100);
  }
  CHECK(review_asset("missing.js").empty());
  CHECK(review_asset("index.html").find("{{data}}") != std::string::npos);
}

TEST_CASE("index.html holds the style, the script and the data inline", "[review]") {
  const std::string html = review_page_html(two_frame_page("scenes/ball.json"));
  CHECK(html.find(std::string(review_asset("review.css"))) != std::string::npos);
  for (const char* script : {"review.js", "speed_panel.js", "timing_panel.js", "pass_picker.js"}) {
    INFO(script);
    CHECK(html.find(std::string(review_asset(script))) != std::string::npos);
  }
  CHECK(html.find("{{") == std::string::npos);
  const nlohmann::json data = nlohmann::json::parse(inline_data(html));
  CHECK(data["title"] == "scenes/ball.json");
  CHECK(data["fps_text"] == "24000/1001");
  CHECK(data["fps"].get<double>() == Approx(23.976023976));
  CHECK(data["frames"].size() == 2);
  CHECK(data["frames"][1]["image"] == "frames/frame.0002.png");
  CHECK(data["golden"].is_null());
  CHECK(data["live"] == false);
}

TEST_CASE("no name in the data can end the script or open a comment", "[review]") {
  const std::string hostile = "</script><!--<script>{{review.js}}</SCRIPT>";
  const std::string html = review_page_html(two_frame_page(hostile));
  const std::string data = inline_data(html);
  CHECK(data.find('<') == std::string::npos);
  CHECK(nlohmann::json::parse(data)["title"] == hostile);
}

TEST_CASE("golden verdicts: idiff's names, an infinite PSNR as null", "[review]") {
  ReviewPage page = two_frame_page("s.json");
  page.golden = GoldenSettings{"golden/s.####.png", golden_compare_options()};
  CompareReport same;
  same.psnr = std::numeric_limits<double>::infinity();
  CompareReport different;
  different.result = CompareResult::failure;
  different.psnr = 31.5;
  different.max_error = 0.25;
  page.frames[0].golden = GoldenComparison{"frames/golden.0001.png", "frames/difference.0001.png", same};
  page.frames[1].golden = GoldenComparison{"frames/golden.0002.png", "", different};
  const nlohmann::json data = review_data(page);
  CHECK(data["frames"][0]["golden"]["verdict"] == "PASS");
  CHECK(data["frames"][0]["golden"]["psnr"].is_null());
  CHECK(data["frames"][1]["golden"]["verdict"] == "FAILURE");
  CHECK(data["frames"][1]["golden"]["psnr"] == 31.5);
  CHECK(data["frames"][1]["golden"]["difference"].is_null());
  CHECK(data["golden"]["fail"].get<double>() == Approx(0.004));
  CHECK(data["golden"]["fail_percent"].get<double>() == Approx(0.02));
  CHECK(data["golden"]["hard_fail"].get<double>() == Approx(0.012));
}

TEST_CASE("each graph curve has its object's colour in sRGB", "[review]") {
  ObjectSpeed ball;
  ball.name = "ball";
  ball.color = {0.9, 0.3, 0.1};  // sRGB 0.955, 0.584, 0.349: 243, 149, 89
  ball.samples = {SpeedSample{}};
  const nlohmann::json speed = speed_graph_json("s.json", {ball});
  CHECK(speed["objects"][0]["color"] == "#f39559");
  CHECK(speed["objects"][0]["name"] == "ball");
}

TEST_CASE("file URLs percent-encode what a URL may not hold", "[review]") {
  CHECK(file_url("/tmp/review/index.html") == "file:///tmp/review/index.html");
  CHECK(file_url("/tmp/a b/\xc3\xbc#1/index.html") == "file:///tmp/a%20b/%C3%BC%231/index.html");
  CHECK(file_url("/tmp/x/../y/./index.html") == "file:///tmp/y/index.html");
}

TEST_CASE("a review folder names its files relative to the page", "[review]") {
  const ReviewFolder folder("/tmp/review");
  CHECK(folder.page() == "/tmp/review/index.html");
  CHECK(folder.frame_pattern() == "/tmp/review/frames/frame.####.png");
  CHECK(folder.frame_path("golden", 7) == "/tmp/review/frames/golden.0007.png");
  CHECK(folder.url_of(folder.frame_path("difference", 12)) == "frames/difference.0012.png");
}
