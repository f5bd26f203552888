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
#include <vector>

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
  // A frame already written, whose pixel memory the next render may reuse (Renderer::render's
  // `storage`): the pages are then not faulted in again every frame. Empty when none is spare.
  [[nodiscard]] image::Image spare_image();
  // Waits for every queued frame; returns the first write error, if any. Safe to call twice.
  std::optional<std::string> finish();
  // True once a write failed; later frames are dropped.
  [[nodiscard]] bool failed() const noexcept { return failed_; }
  [[nodiscard]] int written() const noexcept { return written_; }
  // After finish(): seconds the writer thread spent encoding and writing files, and seconds push()
  // waited for room in the queue (the renderer outrunning the writer).
  [[nodiscard]] double encode_seconds() const noexcept { return encode_seconds_; }
  [[nodiscard]] double wait_seconds() const noexcept { return wait_seconds_; }

  // Frames queued at most: a sequence then has capacity + 2 frames in flight (one tracing, the
  // queued ones, one being written), each a frame buffer first touched once per process.
  // Measured (2026-12-22, sphere of bench/user_render_benchmark.sh, 6 alternating rounds at load
  // 8.4): 1 instead of 2 spared one 16 MiB buffer (0.4-19 ms of page faults on this VM) but no
  // measurable CPU (EXR 0.77 s against 0.76 s), while the tracer waited for the writer 3.5x longer
  // (EXR wait_s 0.16 s against 0.045 s) and the wall time grew 6 %; PNG, whose writer keeps up,
  // did not change. So 2.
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
  std::vector<image::Image> spare_;  // written frames, at most `capacity`
  bool done_ = false;
  std::atomic<bool> failed_{false};
  std::atomic<int> written_{0};
  std::optional<std::string> error_;
  double encode_seconds_ = 0;  // written by the writer thread only
  double wait_seconds_ = 0;    // written by push() only
  std::thread thread_;         // last: started once everything above exists
};

}  // namespace pace::sequence
