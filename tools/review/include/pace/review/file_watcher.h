#pragma once
// Which of a set of files changed on disk, through Linux's inotify. Each file's directory is
// watched rather than the file itself, so that an editor that saves by writing a new file and
// renaming it over the old one (vim, sed -i, most IDEs) is seen as well as one writing in place.

#include <filesystem>
#include <map>
#include <set>
#include <vector>

namespace pace::review {

class FileWatcher {
 public:
  // Throws std::runtime_error when inotify is not available.
  FileWatcher();
  ~FileWatcher();
  FileWatcher(const FileWatcher&) = delete;
  FileWatcher& operator=(const FileWatcher&) = delete;

  // A descriptor that becomes readable when something happened in a watched directory (for poll()).
  [[nodiscard]] int descriptor() const noexcept { return descriptor_; }

  // Watches exactly `files` from now on. A directory that cannot be watched is skipped (its files
  // then never report a change).
  void watch(const std::vector<std::filesystem::path>& files);

  // Reads what is pending without waiting; true when a watched file was written and closed,
  // renamed into place, or removed.
  bool changed() { return !changed_files().empty(); }
  // The same, naming the watched files (absolute, normalised) that changed.
  std::set<std::filesystem::path> changed_files();

 private:
  int descriptor_ = -1;
  std::map<int, std::filesystem::path> directories_;  // inotify watch descriptor → directory
  std::set<std::filesystem::path> files_;             // absolute, normalised
};

}  // namespace pace::review
