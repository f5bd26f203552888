#include "pace/review/live_session.h"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iterator>
#include <set>
#include <string_view>
#include <system_error>

#include <fmt/core.h>

#include "pace/image/frame_pattern.h"
#include "pace/image/frame_rate.h"
#include "pace/review/pass_previews.h"
#include "pace/review/review_folder.h"
#include "pace/review/speed_panel.h"
#include "pace/review/timing_editor.h"
#include "pace/scene/scene_files.h"
#include "pace/sequence/sequence_render.h"

namespace pace::review {

namespace fs = std::filesystem;

// One rendering of every frame: a quarter size with one sample first, so an edit shows at once,
// then full size.
struct LiveSession::Pass {
  const char* label;  // after "rendering n/N"
  int divisor;        // of the image's sides
  bool preview;       // one sample per pixel
};

namespace {

constexpr const char* frames_folder = "frames";
// How long a pass no frame on the page shows any more is kept for pages still fetching it.
constexpr auto pass_grace = std::chrono::seconds(3);

std::string pass_status(int done, int total, const char* label) {
  return fmt::format("rendering {}/{}{}", done, total, label);
}

// Digits only, at least one.
bool all_digits(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The pass a frame URL ("frames/<pass>/frame.0001.png") belongs to, or 0.
int pass_of(std::string_view url) {
  const std::string_view prefix = "frames/";
  if (url.substr(0, prefix.size()) != prefix) return 0;
  const std::string_view pass = url.substr(prefix.size(), url.find('/', prefix.size()) - prefix.size());
  return all_digits(pass) && pass.size() < 9 ? std::stoi(std::string(pass)) : 0;
}

// The URLs the session makes: "frames/<pass>/frame.<frame>.png" and "frames/strobe-<generation>.png".
bool is_session_url(std::string_view url) {
  const auto between = [](std::string_view text, std::string_view before, std::string_view after) {
    if (text.size() < before.size() + after.size() || text.substr(0, before.size()) != before ||
        text.substr(text.size() - after.size()) != after)
      return std::string_view();
    return text.substr(before.size(), text.size() - before.size() - after.size());
  };
  if (all_digits(between(url, "frames/strobe-", ".png"))) return true;
  if (pass_of(url) == 0) return false;
  const std::string_view name = url.substr(url.find('/', 7) + 1);  // after "frames/<pass>/"
  std::string_view frame = between(name, "frame.", ".png");
  if (!frame.empty() && frame.front() == '-') frame.remove_prefix(1);
  return all_digits(frame);
}

// The ETag of the scene file as it is now (read just after loading it), so the page can tell its
// own edit has been loaded; empty for a file that cannot be read.
std::string file_etag(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return {};
  return content_etag(std::string(std::istreambuf_iterator<char>(in), {}));
}

}  // namespace

LiveSession::LiveSession(LiveSettings settings, sequence::PreparedRender first, fs::path work_directory)
    : settings_(std::move(settings)), work_(std::move(work_directory)), first_(std::move(first)) {
  page_.live = true;
  page_.editable = settings_.editable;
  page_.retime = settings_.retime;
  page_.status = "loading";
  page_.onion_frames = settings_.onion_frames;
  worker_ = std::thread([this] { run(); });
}

LiveSession::~LiveSession() {
  stop();
  worker_.join();
}

void LiveSession::reload() {
  ++requested_;
  const std::lock_guard lock(mutex_);
  wake_worker_.notify_all();
}

void LiveSession::stop() {
  stopping_ = true;
  const std::lock_guard lock(mutex_);
  wake_worker_.notify_all();
  wake_clients_.notify_all();
}

std::string live_output_pattern(const fs::path& work, const sequence::RenderRequest& request) {
  return (work / frames_folder / (request.aov.empty() ? "pass.####.png" : "pass.####.exr")).string();
}

bool LiveSession::superseded(long generation) const noexcept { return stopping_ || requested_ != generation; }

void LiveSession::run() {
  long started = 0;
  for (;;) {
    std::optional<sequence::PreparedRender> prepared;
    long generation = 0;
    {
      std::unique_lock lock(mutex_);
      // While idle, passes no page shows any more go once their grace is over.
      while (!wake_worker_.wait_for(lock, pass_grace, [&] { return stopping_ || requested_ != started; })) {
        lock.unlock();
        remove_unused_passes();
        lock.lock();
      }
      if (stopping_) return;
      generation = started = requested_;
      prepared.swap(first_);  // the first generation was loaded by the caller
    }
    render_generation(generation, std::move(prepared));
  }
}

void LiveSession::render_generation(long generation, std::optional<sequence::PreparedRender> prepared) {
  static constexpr Pass passes[] = {{" (quarter size)", 4, true}, {"", 1, false}};
  try {
    if (!prepared) {
      sequence::RenderRequest options = settings_.render;
      options.output = live_output_pattern(work_, options);
      prepared = sequence::prepare_render(options);
    }
    const SpeedPanel panel = publish_scene(*prepared);
    for (const Pass& pass : passes)
      if (!render_pass(generation, *prepared, pass)) return;

    std::string strobe, caption;
    const fs::path file = work_ / frames_folder / fmt::format("strobe-{}.png", generation);
    if (write_strobe(panel, prepared->scene, settings_.strobe_every, file)) {
      strobe = fmt::format("{}/strobe-{}.png", frames_folder, generation);
      caption = strobe_caption(settings_.strobe_every);
    }
    {
      const std::lock_guard lock(mutex_);
      page_.strobe = strobe;
      page_.strobe_caption = caption;
    }
    remove_unused_passes();  // the quarter-size pass, now every frame is full size, after its grace
    const std::lock_guard lock(mutex_);
    page_.status = "ready";
    ++state_version_;
    wake_clients_.notify_all();
  } catch (const std::exception& e) {
    publish_error(e.what());
  }
}

SpeedPanel LiveSession::publish_scene(const sequence::PreparedRender& prepared) {
  ReviewPage next;
  next.live = true;
  next.editable = settings_.editable;
  next.retime = settings_.retime;
  next.source_etag = file_etag(prepared.scene.file);
  next.title = prepared.job.scene_label;
  next.rate = image::frame_rate_from_fps(prepared.scene.fps);
  next.width = prepared.job.settings.width;
  next.height = prepared.job.settings.height;
  next.onion_frames = settings_.onion_frames;
  next.status = pass_status(0, static_cast<int>(prepared.job.frames.size()), " (quarter size)");
  SpeedPanel panel = measure_speed_panel(prepared.scene, prepared.job.scene_label, prepared.job.frames);
  next.speed = panel.graph;
  next.speed_note = panel.note;
  std::vector<fs::path> watched;
  for (const std::string& file : scene::scene_input_files(prepared.scene)) watched.emplace_back(file);

  const std::lock_guard lock(mutex_);
  // The last good frames stay on the page until this scene's replace them.
  for (const int frame : prepared.job.frames) {
    const auto old = std::find_if(page_.frames.begin(), page_.frames.end(),
                                  [frame](const ReviewFrame& f) { return f.frame == frame; });
    next.frames.push_back({frame, old != page_.frames.end() ? old->image : std::string(), std::nullopt});
  }
  page_ = std::move(next);
  ++scene_version_;
  ++state_version_;
  if (watched != watched_) {
    watched_ = std::move(watched);
    ++watched_version_;
  }
  wake_clients_.notify_all();
  return panel;
}

bool LiveSession::render_pass(long generation, const sequence::PreparedRender& prepared, const Pass& pass) {
  int pass_number = 0;
  {
    const std::lock_guard lock(mutex_);
    pass_number = current_pass_ = next_pass_++;
  }
  remove_unused_passes();  // those that no frame on the page has shown for a while
  const fs::path directory = work_ / frames_folder / std::to_string(pass_number);
  fs::create_directories(directory);
  sequence::SequenceJob job = prepared.job;
  // Rendered as EXR, uncompressed (quick to write and read back), then shown as display frames.
  job.pattern = (directory / "render.####.exr").string();
  job.compression = image::ExrCompression::none;
  job.skip_existing = false;
  if (pass.divisor > 1) {
    job.settings.width = std::max(1, job.settings.width / pass.divisor);
    job.settings.height = std::max(1, job.settings.height / pass.divisor);
  }
  if (pass.preview) {
    job.settings.samples = 1;
    job.aovs = {};  // the pass picker shows the full-size frames' passes only
  }

  const int total = static_cast<int>(job.frames.size());
  int done = 0;  // guarded by mutex_ (frames are written on the pipeline's writer thread)
  sequence::SequenceHooks hooks;
  hooks.frame_written = [&](int frame, const std::string& path) {
    const std::string shown = image::expand_frame_pattern((directory / "frame.####.png").string(), frame);
    try {
      write_display_frame(path, shown, 0, 0);
    } catch (const std::exception& e) {
      publish_error(e.what());
      return;
    }
    const std::lock_guard lock(mutex_);
    const auto at = std::lower_bound(page_.frames.begin(), page_.frames.end(), frame,
                                     [](const ReviewFrame& f, int wanted) { return f.frame < wanted; });
    if (at != page_.frames.end() && at->frame == frame)
      at->image = fmt::format("{}/{}/{}", frames_folder, pass_number, fs::path(shown).filename().string());
    page_.status = pass_status(++done, total, pass.label);
    ++state_version_;
    wake_clients_.notify_all();
  };
  hooks.cancel_requested = [&] { return superseded(generation); };
  const sequence::SequenceResult result = sequence::render_sequence(prepared.scene, prepared.prototypes, job, hooks);
  if (result.error) {
    publish_error(*result.error);
    return false;
  }
  if (result.cancelled) return false;
  std::fprintf(stderr, "pace serve: %zu frames at %dx%d, %d samples%s: %.2f s\n", result.rendered.size(),
               job.settings.width, job.settings.height, job.settings.samples, pass.label, result.total_seconds);
  if (job.aovs.any()) {
    // The pass picker's data, as `pace review` makes it; the page gets it with the scene again.
    std::vector<PassSource> sources;
    for (const int frame : job.frames) sources.push_back({frame, image::expand_frame_pattern(job.pattern, frame)});
    nlohmann::json previews = pass_previews_json(sources, job.settings.width, job.settings.height);
    const std::lock_guard lock(mutex_);
    if (superseded(generation)) return false;  // a newer scene's page has no place for these
    page_.passes = std::move(previews);
    ++scene_version_;
    wake_clients_.notify_all();
  }
  return !superseded(generation);
}

void LiveSession::publish_error(const std::string& message) {
  std::fprintf(stderr, "pace serve: %s\n", message.c_str());
  const std::lock_guard lock(mutex_);
  page_.error = message;
  page_.status = "error";
  ++state_version_;
  wake_clients_.notify_all();
}

void LiveSession::remove_unused_passes() {
  std::set<std::string> kept;
  {
    const std::lock_guard lock(mutex_);
    for (const ReviewFrame& frame : page_.frames)
      if (const int pass = pass_of(frame.image); pass > 0) kept.insert(std::to_string(pass));
    kept.insert(std::to_string(current_pass_));
    if (!page_.strobe.empty()) kept.insert(fs::path(page_.strobe).filename().string());
  }
  std::error_code error;
  const auto now = std::chrono::steady_clock::now();
  for (const auto& entry : fs::directory_iterator(work_ / frames_folder, error)) {
    const std::string name = entry.path().filename().string();
    if (kept.count(name) != 0) {
      unused_since_.erase(name);
      continue;
    }
    const auto since = unused_since_.emplace(name, now).first->second;
    if (now - since < pass_grace) continue;
    fs::remove_all(entry.path(), error);
    unused_since_.erase(name);
  }
}

std::string LiveSession::page_html() {
  const std::lock_guard lock(mutex_);
  return review_page_html(page_);
}

std::optional<std::string> LiveSession::next_events(EventCursor& cursor, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  wake_clients_.wait_for(lock, timeout,
                         [&] { return stopping_ || cursor.scene != scene_version_ || cursor.state != state_version_; });
  if (stopping_) return std::nullopt;
  std::string events;
  if (cursor.scene != scene_version_) {
    events += fmt::format("event: scene\ndata: {}\n\n", review_data(page_).dump());
    cursor.scene = scene_version_;
  }
  if (cursor.state != state_version_) {
    events += fmt::format("event: state\ndata: {}\n\n", review_state(page_).dump());
    cursor.state = state_version_;
  }
  return events;
}

std::optional<fs::path> LiveSession::file_of(const std::string& url) const {
  if (!is_session_url(url)) return std::nullopt;
  fs::path file = work_ / url;
  std::error_code error;
  if (!fs::is_regular_file(file, error)) return std::nullopt;
  return file;
}

std::vector<fs::path> LiveSession::watched_files(long& version) {
  const std::lock_guard lock(mutex_);
  version = watched_version_;
  return watched_;
}

}  // namespace pace::review
