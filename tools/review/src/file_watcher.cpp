#include "pace/review/file_watcher.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fmt/core.h>
#include <sys/inotify.h>
#include <unistd.h>

namespace pace::review {
namespace {

namespace fs = std::filesystem;

fs::path normalised(const fs::path& file) { return fs::absolute(file).lexically_normal(); }

// What a saved, replaced or deleted file looks like to inotify in its directory.
constexpr std::uint32_t file_events = IN_CLOSE_WRITE | IN_MOVED_TO | IN_DELETE;

}  // namespace

FileWatcher::FileWatcher() : descriptor_(inotify_init1(IN_NONBLOCK | IN_CLOEXEC)) {
  if (descriptor_ < 0) throw std::runtime_error(fmt::format("inotify: {}", std::strerror(errno)));
}

FileWatcher::~FileWatcher() { ::close(descriptor_); }

void FileWatcher::watch(const std::vector<fs::path>& files) {
  for (const auto& [watch, directory] : directories_) inotify_rm_watch(descriptor_, watch);
  directories_.clear();
  files_.clear();
  std::set<fs::path> directories;
  for (const fs::path& file : files) {
    files_.insert(normalised(file));
    directories.insert(normalised(file).parent_path());
  }
  for (const fs::path& directory : directories) {
    const int watch = inotify_add_watch(descriptor_, directory.c_str(), file_events);
    if (watch >= 0) directories_[watch] = directory;
  }
}

std::set<fs::path> FileWatcher::changed_files() {
  std::set<fs::path> changed;
  alignas(inotify_event) char buffer[16 * 1024];
  for (;;) {
    const ssize_t length = ::read(descriptor_, buffer, sizeof buffer);
    if (length <= 0) break;  // EAGAIN: nothing more pending
    for (ssize_t at = 0; at < length;) {
      const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
      at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
      const auto directory = directories_.find(event->wd);
      if (directory == directories_.end() || event->len == 0) continue;
      if ((event->mask & file_events) == 0) continue;
      if (const fs::path file = directory->second / event->name; files_.count(file) != 0) changed.insert(file);
    }
  }
  return changed;
}

}  // namespace pace::review
