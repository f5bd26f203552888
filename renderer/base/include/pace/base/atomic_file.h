#pragma once
// Files that appear whole or not at all. Each is written under a temporary name beside its target
// (".<stem>.pace-tmp-<pid>-<n>-<host><extension>"), flushed to the disk and renamed into place, so
// a reader (or a render resumed with --skip-existing) sees the old file or the complete new one.
// Frames, GIFs and every other file pace writes go through here. The host (the short host name)
// matters on a shared filesystem, where farm tasks on several machines write into one folder.

#include <filesystem>
#include <span>
#include <string_view>

namespace pace::base {

// What marks a temporary name; remove_stale_temporaries() looks for it.
inline constexpr std::string_view temporary_marker = ".pace-tmp-";

// A name beside `target` that no other writer (thread or process) uses at the same time.
std::filesystem::path temporary_path_for(const std::filesystem::path& target);

// Writes `bytes` to `target`, creating missing directories. Every write() and fsync() is checked
// (OpenEXR's own writer does not report a full disk). Throws std::runtime_error
// "<target>: <reason>"; nothing is left at the temporary name on failure.
void write_file_atomically(const std::filesystem::path& target, std::span<const unsigned char> bytes);

// For writers that need a file name of their own (OpenImageIO's GIF writer): a temporary file
// beside `target` that commit() flushes and renames into place. Removed on destruction unless
// committed.
class AtomicFile {
 public:
  // Creates missing directories; throws std::runtime_error if they cannot be made.
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  [[nodiscard]] const std::filesystem::path& temporary() const noexcept { return temporary_; }
  [[nodiscard]] const std::filesystem::path& target() const noexcept { return target_; }

  // Flushes the temporary file to the disk and renames it to the target. Throws std::runtime_error.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

// Removes, in `directory`, the temporary files of processes of this machine that no longer run (a
// killed render). Another machine's temporaries are left alone: its process ids mean nothing here.
// Returns how many it removed.
int remove_stale_temporaries(const std::filesystem::path& directory);

}  // namespace pace::base
