// LiveSession, the heart of `pace serve`, in process: it renders a quarter size and then full,
// a reload cancels the render under way (the pipeline's cancel_requested), a scene that stops
// parsing keeps the last good frames and reports its error, and only its own files are served.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "pace/review/live_session.h"
#include "scratch_directory.h"

using namespace pace::review;
using namespace pace::measure;
using namespace pace::compare;
using namespace pace;
using pace::test::ScratchDirectory;
using pace::test::write_text;

namespace {

std::string scene_text(int last_frame, double red) {
  return fmt::format(R"({{"frames": {{"start": 1, "end": {}}}, "image": {{"width": 64, "height": 32, "samples": 1}},
    "camera": {{"projection": "orthographic", "position": [0, 10, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "height": 4}},
    "lights": [{{"type": "ambient", "color": [1, 1, 1]}}],
    "objects": [{{"name": "ball", "shape": "sphere", "radius": 0.5, "color": [{}, 0.2, 0.2],
                 "position": {{"path": {{"type": "catmull-rom", "points": [[-2, 0, 0], [2, 0, 0]]}},
                              "timing": {{"type": "constant-speed"}}}}}}]}})",
                     last_frame, red);
}

// Follows a session's event stream as a page does, keeping the latest "state".
class Follower {
 public:
  explicit Follower(LiveSession& session) : session_(session) {}

  // The first state for which `wanted` holds, within 60 s (a guard against hanging, not a timing).
  template <typename Predicate>
  nlohmann::json until(Predicate wanted) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
      const auto events = session_.next_events(cursor_, std::chrono::milliseconds(200));
      REQUIRE(events.has_value());
      std::size_t at = 0;
      while ((at = events->find("event: ", at)) != std::string::npos) {
        const std::size_t line_end = events->find('\n', at);
        const std::string name = events->substr(at + 7, line_end - at - 7);
        const std::size_t data_end = events->find("\n\n", line_end);
        const auto data = nlohmann::json::parse(events->substr(line_end + 7, data_end - line_end - 7));
        if (name == "scene") scene = data;
        if (name == "state") state = data;
        at = data_end;
      }
      if (!state.is_null() && wanted(state)) return state;
    }
    FAIL("no such state within 60 s; the last: " << state.dump());
    return {};
  }

  nlohmann::json scene, state;

 private:
  LiveSession& session_;
  EventCursor cursor_;
};

}  // namespace

TEST_CASE("a live session renders, follows reloads and keeps the last good frames", "[review]") {
  const ScratchDirectory directory;
  const std::string scene_file = directory.file("scene.json");
  write_text(scene_file, scene_text(600, 0.9));
  std::filesystem::create_directories(directory.path() / "work");
  sequence::RenderRequest options;
  options.scene = scene_file;
  options.output = directory.file("work/frames/pass.####.png");
  LiveSession session({options, default_onion_frames, default_strobe_every}, sequence::prepare_render(options),
                      directory.path() / "work");
  Follower page(session);

  // 600 frames: the quarter-size pass has just begun when the scene shrinks to 4 frames.
  page.until([](const nlohmann::json& s) { return s["status"] == "rendering 0/600 (quarter size)"; });
  write_text(scene_file, scene_text(4, 0.1));
  session.reload();
  const nlohmann::json ready =
      page.until([](const nlohmann::json& s) { return s["status"] == "ready" && s["frames"].size() == 4; });
  CHECK(page.scene["frames"].size() == 4);
  CHECK(page.scene["width"] == 64);
  CHECK(page.scene["speed"]["objects"][0]["name"] == "ball");
  // Pass 1 (the first scene's quarter size) was cancelled; the new scene's are passes 2 and 3.
  for (const auto& url : ready["frames"]) {
    INFO(url);
    CHECK(url.get<std::string>().rfind("frames/3/frame.", 0) == 0);
    CHECK(session.file_of(url.get<std::string>()).has_value());
  }
  // Passes no frame shows go after a grace of a few seconds (a page may still be fetching them).
  const auto gone = [&](const char* pass) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::filesystem::exists(directory.path() / "work/frames" / pass) &&
           std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    return !std::filesystem::exists(directory.path() / "work/frames" / pass);
  };
  CHECK(gone("1"));
  CHECK(gone("2"));  // replaced by pass 3
  CHECK(session.file_of(ready["strobe"].get<std::string>()).has_value());

  CHECK_FALSE(session.file_of("frames/../scene.json").has_value());
  CHECK_FALSE(session.file_of("frames/3/../../scene.json").has_value());
  CHECK_FALSE(session.file_of("frames/3/frame.0/../../../scene.png").has_value());
  CHECK_FALSE(session.file_of("frames/3/frame.0099.png").has_value());
  CHECK_FALSE(session.file_of("index.html").has_value());

  // A broken edit: the error, and the same frames.
  write_text(scene_file, "{\"frames\": ");
  session.reload();
  const nlohmann::json broken =
      page.until([](const nlohmann::json& s) { return !s["error"].get<std::string>().empty(); });
  CHECK_THAT(broken["error"].get<std::string>(), Catch::Contains("scene.json:1:") && Catch::Contains("invalid JSON"));
  CHECK(broken["frames"] == ready["frames"]);
  CHECK(session.page_html().find("\"live\":true") != std::string::npos);

  long version = 0;
  const auto watched = session.watched_files(version);
  REQUIRE(watched.size() == 1);
  CHECK(watched[0] == scene_file);

  session.stop();
  EventCursor late;
  CHECK_FALSE(session.next_events(late, std::chrono::milliseconds(10)).has_value());
}
