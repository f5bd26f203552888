#pragma once
// What `pace serve` serves: the review page of a scene that is rendered again whenever it changes.
// A worker thread renders through the one sequence pipeline, each time in two passes — a quarter
// size first, then full — and a newer change cancels a render under way (the pipeline's
// cancel_requested). Every finished frame is published at once; a reload that fails keeps the
// last good frames and publishes the one-line error. Pages follow by Server-Sent Events.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "pace/review/review_page.h"
#include "pace/review/speed_panel.h"
#include "pace/sequence/render_request.h"

namespace pace::review {

struct LiveSettings {
  sequence::RenderRequest render;  // output is chosen by the session
  int onion_frames = default_onion_frames;
  int strobe_every = default_strobe_every;
  bool editable = false;  // the page's timing editor writes through the edit routes
  bool retime = false;    // ... or, for a glTF asset, retimed copies through POST /api/retime
};

// The output pattern a live session's render request is prepared with, in its work folder's
// frames/ (each pass renders to a pattern of its own): EXR when the request has passes (--aov).
std::string live_output_pattern(const std::filesystem::path& work, const sequence::RenderRequest& request);

// What one event-stream client has seen.
struct EventCursor {
  long scene = 0;
  long state = 0;
};

class LiveSession {
 public:
  // Starts rendering `first` (already prepared by the caller, who reported its bad input) into
  // frames under `work_directory`, which the session owns from now on.
  LiveSession(LiveSettings settings, sequence::PreparedRender first, std::filesystem::path work_directory);
  ~LiveSession();  // stops and joins the worker
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;

  // A watched file changed: load the scene again and render it (cancelling what is under way).
  void reload();
  // Ends the worker's render and every wait in next_events().
  void stop();

  // index.html as it should be now.
  std::string page_html();
  // The Server-Sent Events a client at `cursor` has not seen ("scene" then "state"), waiting up to
  // `timeout` for some: empty when none came, nothing once the session stops.
  std::optional<std::string> next_events(EventCursor& cursor, std::chrono::milliseconds timeout);
  // The file behind a frame or strobe URL of the page ("frames/…"), if it is one the session made.
  std::optional<std::filesystem::path> file_of(const std::string& url) const;

  // The scene file and what it names, at the last load that succeeded; `version` changes with it.
  std::vector<std::filesystem::path> watched_files(long& version);

 private:
  struct Pass;
  void run();
  void render_generation(long generation, std::optional<sequence::PreparedRender> prepared);
  bool render_pass(long generation, const sequence::PreparedRender& prepared, const Pass& pass);
  // Publishes the new scene's page (frames not yet rendered) and returns its speed panel.
  SpeedPanel publish_scene(const sequence::PreparedRender& prepared);
  void publish_error(const std::string& message);
  // Removes the pass folders no frame on the page has shown for a grace period (a page may still be
  // fetching frames of the state before: edits by dragging start a new render every few hundred ms).
  void remove_unused_passes();
  [[nodiscard]] bool superseded(long generation) const noexcept;

  LiveSettings settings_;
  std::filesystem::path work_;
  std::mutex mutex_;
  std::condition_variable wake_worker_, wake_clients_;
  ReviewPage page_;  // guarded by mutex_, as everything below until the atomics
  long scene_version_ = 1, state_version_ = 1;
  std::vector<std::filesystem::path> watched_;
  long watched_version_ = 0;
  std::optional<sequence::PreparedRender> first_;
  int next_pass_ = 1;
  int current_pass_ = 0;
  std::map<std::string, std::chrono::steady_clock::time_point> unused_since_;  // the worker's own
  std::atomic<long> requested_{1};  // the generation wanted: one more per reload()
  std::atomic<bool> stopping_{false};
  std::thread worker_;  // last: started once everything above exists
};

}  // namespace pace::review
