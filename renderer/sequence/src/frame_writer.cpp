#include "pace/sequence/frame_writer.h"

#include <exception>
#include <utility>

namespace pace::sequence {

FrameWriter::FrameWriter(image::OutputMetadata metadata, image::ExrCompression compression, WrittenCallback written)
    : metadata_(std::move(metadata)),
      compression_(compression),
      written_callback_(std::move(written)),
      thread_([this] { run(); }) {}

FrameWriter::~FrameWriter() { finish(); }

void FrameWriter::push(int frame, std::string path, image::Image image) {
  std::unique_lock lock(mutex_);
  space_.wait(lock, [&] { return queue_.size() < capacity || failed_; });
  queue_.push_back(Pending{frame, std::move(path), std::move(image)});
  ready_.notify_one();
}

std::optional<std::string> FrameWriter::finish() {
  {
    std::lock_guard lock(mutex_);
    done_ = true;
    ready_.notify_one();
  }
  if (thread_.joinable()) thread_.join();
  return error_;
}

void FrameWriter::run() {
  for (;;) {
    Pending pending;
    {
      std::unique_lock lock(mutex_);
      ready_.wait(lock, [&] { return !queue_.empty() || done_; });
      if (queue_.empty()) return;
      pending = std::move(queue_.front());
      queue_.pop_front();
      space_.notify_one();
    }
    if (failed_) continue;
    try {
      image::OutputMetadata metadata = metadata_;
      metadata.frame = pending.frame;
      image::write_image(pending.image, pending.path, metadata, compression_);
      ++written_;
      if (written_callback_) written_callback_(pending.frame, pending.path);
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      error_ = e.what();
      failed_ = true;
      space_.notify_all();
    }
  }
}

}  // namespace pace::sequence
