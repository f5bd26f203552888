#pragma once
// Encodes and writes rendered frames on a thread of its own while the next frame renders. At most
// `capacity` frames wait, so memory stays flat however long the sequence. Each file is written
// atomically (pace/base/atomic_file.h).

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "pace/image/image.h"
#include "pace/image/image_output.h"

namespace pace::sequence {

class FrameWriter {
 public:
  // Called on the writer thread after each frame is on disk.
  using WrittenCallback = std::function<void(int frame, const std::string& path)>;

  FrameWriter(image::OutputMetadata metadata, image::ExrCompression compression, WrittenCallback written = {});
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Queues a frame, waiting while `capacity` frames are already queued.
  void push(int frame, std::string path, image::Image image);
  // Waits for every queued frame; returns the first write error, if any. Safe to call twice.
  std::optional<std::string> finish();
  // True once a write failed; later frames are dropped.
  [[nodiscard]] bool failed() const noexcept { return failed_; }
  [[nodiscard]] int written() const noexcept { return written_; }

  static constexpr std::size_t capacity = 2;

 private:
  struct Pending {
    int frame = 0;
    std::string path;
    image::Image image;
  };
  void run();

  image::OutputMetadata metadata_;
  image::ExrCompression compression_;
  WrittenCallback written_callback_;
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<Pending> queue_;
  bool done_ = false;
  std::atomic<bool> failed_{false};
  std::atomic<int> written_{0};
  std::optional<std::string> error_;
  std::thread thread_;  // last: started once everything above exists
};

}  // namespace pace::sequence
