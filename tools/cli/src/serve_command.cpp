// `pace serve`: the review page of a scene, live. A local HTTP server (cpp-httplib, 127.0.0.1
// unless --host) serves the page; inotify follows the scene file and the files it names, and each
// change renders again (live_session.h), which open pages follow by Server-Sent Events.
// Ctrl-C (SIGINT) or SIGTERM stops it cleanly: renders cancelled, connections closed, frames removed.

#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/signalfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

#include <fmt/core.h>
#include <httplib.h>

#include "pace/base/input_error.h"
#include "pace/cli/command.h"
#include "pace/cli/page_flags.h"
#include "pace/cli/render_options.h"
#include "pace/review/file_watcher.h"
#include "pace/review/live_session.h"
#include "pace/scene/scene_files.h"
#include "serve_edit_routes.h"

namespace pace::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Editors write a file in several steps; changes this close together render once.
constexpr auto settle_time = std::chrono::milliseconds(100);
// How long an event stream waits before a keep-alive comment (which also finds closed pages).
constexpr auto keep_alive_interval = std::chrono::seconds(10);

struct ServeOptions {
  sequence::RenderRequest render;
  std::string host = "127.0.0.1";
  int port = 8080;
  bool allow_edits = false;  // the timing editor on a non-loopback --host
  review::PageOptions page;
};

// SIGINT and SIGTERM as a descriptor to poll: blocked in this thread and so in every thread started
// after it (the renderer's, the server's), and read from a signalfd instead.
class SignalStream {
 public:
  SignalStream() {
    sigemptyset(&signals_);
    sigaddset(&signals_, SIGINT);
    sigaddset(&signals_, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals_, &previous_);
    descriptor_ = signalfd(-1, &signals_, SFD_CLOEXEC | SFD_NONBLOCK);
    if (descriptor_ < 0) {
      pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
      throw std::runtime_error(fmt::format("signalfd: {}", std::strerror(errno)));
    }
  }
  ~SignalStream() {
    while (received()) {}  // taken here, so that none is delivered once unblocked
    ::close(descriptor_);
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }
  SignalStream(const SignalStream&) = delete;
  SignalStream& operator=(const SignalStream&) = delete;

  [[nodiscard]] int descriptor() const noexcept { return descriptor_; }
  // True when a signal was pending (and is now taken).
  bool received() const noexcept {
    signalfd_siginfo info{};
    return ::read(descriptor_, &info, sizeof info) == static_cast<ssize_t>(sizeof info);
  }

 private:
  sigset_t signals_{}, previous_{};
  int descriptor_ = -1;
};

// A scratch folder for the rendered frames, removed with everything in it at the end.
class WorkDirectory {
 public:
  WorkDirectory() {
    std::string name = (fs::temp_directory_path() / "pace-serve-XXXXXX").string();
    if (::mkdtemp(name.data()) == nullptr) throw std::runtime_error(fmt::format("{}: {}", name, std::strerror(errno)));
    path_ = name;
  }
  ~WorkDirectory() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  WorkDirectory(const WorkDirectory&) = delete;
  WorkDirectory& operator=(const WorkDirectory&) = delete;
  [[nodiscard]] const fs::path& path() const noexcept { return path_; }

 private:
  fs::path path_;
};

void add_routes(httplib::Server& server, review::LiveSession& session) {
  const auto page = [&session](const httplib::Request&, httplib::Response& response) {
    response.set_header("Cache-Control", "no-store");
    response.set_content(session.page_html(), "text/html; charset=utf-8");
  };
  server.Get("/", page);
  server.Get("/index.html", page);
  server.Get("/events", [&session](const httplib::Request&, httplib::Response& response) {
    response.set_header("Cache-Control", "no-store");
    auto cursor = std::make_shared<review::EventCursor>();
    response.set_chunked_content_provider(
        "text/event-stream", [&session, cursor](std::size_t, httplib::DataSink& sink) {
          const std::optional<std::string> events = session.next_events(*cursor, keep_alive_interval);
          if (!events) {  // stopping: end the stream
            sink.done();
            return true;
          }
          const std::string text = events->empty() ? std::string(": keep-alive\n\n") : *events;
          return sink.write(text.data(), text.size());
        });
  });
  server.Get(R"(/frames/.+)", [&session](const httplib::Request& request, httplib::Response& response) {
    const std::optional<fs::path> file = session.file_of(request.path.substr(1));
    std::ifstream in;
    if (file) in.open(*file, std::ios::binary);
    // A stream never opened is not in a failed state: is_open(), not !in, tells "no such frame".
    if (!in.is_open()) {
      response.status = 404;
      return;
    }
    response.set_header("Cache-Control", "no-store");
    response.set_content(std::string(std::istreambuf_iterator<char>(in), {}), "image/png");
  });
}

int run_serve(const ServeOptions& options) {
  const SignalStream signals;
  const WorkDirectory work;
  sequence::RenderRequest request = options.render;
  request.output = review::live_output_pattern(work.path(), request);
  sequence::PreparedRender first = sequence::prepare_render(request);  // bad input throws before serving
  const review::EditAccess access{options.host, 0, options.allow_edits};
  // The timing editor writes scene files; a glTF asset is edited through POST /api/retime instead.
  std::optional<review::TimingEditor> editor;
  if (!first.scene.from_asset) editor.emplace(first.scene_file);
  const std::filesystem::path served_file = first.scene_file;
  const bool served_asset = first.scene.from_asset;
  review::LiveSettings settings{options.render, options.page.onion, options.page.strobe_every,
                                editor.has_value() && review::edits_enabled(access),
                                first.scene.from_asset && review::edits_enabled(access)};
  const std::string scene_label = first.job.scene_label;
  review::FileWatcher watcher;
  std::vector<fs::path> watched;
  for (const std::string& file : scene::scene_input_files(first.scene)) watched.emplace_back(file);
  watcher.watch(watched);

  httplib::Server server;
  server.new_task_queue = [] { return new httplib::ThreadPool(16); };  // each open page holds one for its events
  server.set_keep_alive_timeout(1);
  // SO_REUSEADDR alone: cpp-httplib's default adds SO_REUSEPORT, with which a second server binds the
  // same port and the kernel splits the connections between the two.
  server.set_socket_options([](socket_t socket) {
    const int yes = 1;
    ::setsockopt(socket, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  const int port = options.port == 0 ? server.bind_to_any_port(options.host)
                                     : (server.bind_to_port(options.host, options.port) ? options.port : -1);
  if (port < 0) {
    fmt::print(stderr, "pace serve: port {} on {} is in use or cannot be opened (--port 0 takes any free port)\n",
               options.port, options.host);
    return exit_failure;
  }

  review::LiveSession session(settings, std::move(first), work.path());
  add_routes(server, session);
  review::EditAccess served = access;
  served.port = port;
  if (editor) add_edit_routes(server, *editor, session, served);
  if (served_asset) add_retime_route(server, served_file, options.render.asset, served);
  // Stops the session first (which ends every event stream), then the server, however this returns.
  struct Serving {
    review::LiveSession& session;
    httplib::Server& server;
    std::thread thread;
    ~Serving() {
      session.stop();
      server.stop();
      thread.join();
    }
  } serving{session, server, std::thread([&server] { server.listen_after_bind(); })};
  fmt::print("pace serve: http://{}:{}/ (Ctrl-C stops)\n", options.host, port);
  std::fflush(stdout);

  long watched_version = 0;
  constexpr Clock::time_point nothing_pending = Clock::time_point::max();
  Clock::time_point settle_until = nothing_pending;  // when the last change has settled
  for (;;) {
    long version = 0;
    std::vector<fs::path> files = session.watched_files(version);
    if (version != watched_version) {  // a reload named other files
      watcher.watch(files);
      watched_version = version;
    }
    pollfd descriptors[2] = {{signals.descriptor(), POLLIN, 0}, {watcher.descriptor(), POLLIN, 0}};
    int timeout_ms = 250;  // also how soon a new set of watched files is taken up
    if (settle_until != nothing_pending) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(settle_until - Clock::now()).count();
      timeout_ms = static_cast<int>(std::clamp<long long>(left, 0, timeout_ms));
    }
    if (::poll(descriptors, 2, timeout_ms) < 0 && errno != EINTR)
      throw std::runtime_error(fmt::format("poll: {}", std::strerror(errno)));
    if ((descriptors[0].revents & POLLIN) != 0 && signals.received()) break;
    if ((descriptors[1].revents & POLLIN) != 0) {
      const std::set<fs::path> changed = watcher.changed_files();
      // The event of the editor's own write was reloaded already (by content: an edit made in an
      // editor since then is another content, and is rendered).
      const bool own_write = changed.size() == 1 && editor &&
                             *changed.begin() == fs::absolute(editor->file()).lexically_normal() &&
                             editor->holds_own_write();
      if (!changed.empty() && !own_write) settle_until = Clock::now() + settle_time;
    }
    if (settle_until != nothing_pending && Clock::now() >= settle_until) {
      settle_until = nothing_pending;
      fmt::print(stderr, "pace serve: {} changed: rendering again\n", scene_label);
      session.reload();
    }
  }
  fmt::print(stderr, "pace serve: stopped\n");
  return exit_ok;
}

}  // namespace

void add_serve_command(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<ServeOptions>();
  CLI::App* serve = app.add_subcommand(
      "serve", "Serve the review page of a scene on a local port, rendering again whenever its files change");
  add_render_options(*serve, options->render, OutputOption::chosen_by_command);
  serve->add_option("--port", options->port, "TCP port (0: any free port; the URL is printed)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  serve->add_option("--host", options->host, "Address to listen on (only this machine by default)")
      ->capture_default_str();
  serve->add_flag("--allow-edits", options->allow_edits,
                  "Let the page's timing editor write the scene even with a --host other than the loopback");
  add_page_options(*serve, options->page);
  serve->callback([options, &action] { action = [options] { return run_serve(*options); }; });
}

}  // namespace pace::cli
