#include "pace/base/atomic_file.h"

#include <atomic>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <fmt/core.h>
#include <unistd.h>

namespace pace::base {
namespace fs = std::filesystem;
namespace {

void create_parent_directories(const fs::path& target) {
  if (!target.has_parent_path()) return;
  std::error_code error;
  fs::create_directories(target.parent_path(), error);
  if (error) throw std::runtime_error(fmt::format("{}: cannot create directory: {}", target.string(), error.message()));
}

// Writes `bytes` to a new file at `path` and flushes it to the disk; returns the reason on
// failure (a full disk, a permission problem), an empty string on success.
std::string write_new_file(const fs::path& path, std::span<const unsigned char> bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return std::strerror(errno);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string reason = n < 0 ? std::strerror(errno) : "short write";
      ::close(fd);
      return reason;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const std::string reason = std::strerror(errno);
    ::close(fd);
    return reason;
  }
  if (::close(fd) != 0) return std::strerror(errno);
  return {};
}

// Flushes an existing file to the disk; returns the reason on failure.
std::string sync_file(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::strerror(errno);
  const bool synced = ::fsync(fd) == 0;
  const std::string reason = synced ? "" : std::strerror(errno);
  ::close(fd);
  return reason;
}

void rename_into_place(const fs::path& temporary, const fs::path& target) {
  std::error_code error;
  fs::rename(temporary, target, error);
  if (error) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw std::runtime_error(
        fmt::format("{}: cannot move the written file into place: {}", target.string(), error.message()));
  }
}

// This machine's name up to its first dot, as temporary names carry it.
const std::string& short_host_name() {
  static const std::string name = [] {
    char buffer[256] = {};
    std::string host = ::gethostname(buffer, sizeof buffer - 1) == 0 ? buffer : "";
    host = host.substr(0, host.find('.'));
    for (char& c : host) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
    }
    return host.empty() ? std::string("localhost") : host;
  }();
  return name;
}

// True if the temporary file `name` (marker at `at`) was made by a process of this machine that no
// longer runs. Names without a host (written before hosts were recorded) count as this machine's.
bool stale_here(const std::string& name, std::size_t at) {
  const char* rest = name.c_str() + at + temporary_marker.size();
  char* end = nullptr;
  const long pid = std::strtol(rest, &end, 10);
  if (pid <= 0) return true;
  if (*end == '-') std::strtol(end + 1, &end, 10);  // the counter
  if (*end == '-') {
    const std::string_view host(end + 1);
    const std::string& here = short_host_name();
    const bool ours = host.substr(0, here.size()) == here && (host.size() == here.size() || host[here.size()] == '.');
    if (!ours) return false;
  }
  return !(::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

}  // namespace

fs::path temporary_path_for(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  const fs::path name = fmt::format(".{}{}{}-{}-{}{}", target.stem().string(), temporary_marker, ::getpid(),
                                    counter.fetch_add(1), short_host_name(), target.extension().string());
  return target.parent_path() / name;
}

void write_file_atomically(const fs::path& target, std::span<const unsigned char> bytes) {
  create_parent_directories(target);
  const fs::path temporary = temporary_path_for(target);
  if (const std::string failure = write_new_file(temporary, bytes); !failure.empty()) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw std::runtime_error(fmt::format("{}: cannot write: {}", target.string(), failure));
  }
  rename_into_place(temporary, target);
}

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  create_parent_directories(target_);
  temporary_ = temporary_path_for(target_);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove(temporary_, ignored);
}

void AtomicFile::commit() {
  if (const std::string failure = sync_file(temporary_); !failure.empty()) {
    throw std::runtime_error(fmt::format("{}: cannot write: {}", target_.string(), failure));
  }
  rename_into_place(temporary_, target_);
  committed_ = true;
}

int remove_stale_temporaries(const fs::path& directory) {
  int removed = 0;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory.empty() ? fs::path(".") : directory, error)) {
    const std::string name = entry.path().filename().string();
    const auto at = name.find(temporary_marker);
    if (name.empty() || name[0] != '.' || at == std::string::npos) continue;
    if (!stale_here(name, at)) continue;
    std::error_code ignored;
    if (fs::remove(entry.path(), ignored)) ++removed;
  }
  return removed;
}

}  // namespace pace::base
