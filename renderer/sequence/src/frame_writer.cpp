#include "pace/sequence/frame_writer.h"

#include <chrono>
#include <exception>
#include <utility>

namespace pace::sequence {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point start, Clock::time_point end) {
  return std::chrono::duration<double>(end - start).count();
}

}  // namespace

FrameWriter::FrameWriter(image::OutputMetadata metadata, image::ExrCompression compression, WrittenCallback written)
    : metadata_(std::move(metadata)),
      compression_(compression),
      written_callback_(std::move(written)),
      thread_([this] { run(); }) {}

FrameWriter::~FrameWriter() { finish(); }

void FrameWriter::push(int frame, std::string path, image::Image image) {
  const Clock::time_point start = Clock::now();
  std::unique_lock lock(mutex_);
  space_.wait(lock, [&] { return queue_.size() < capacity || failed_; });
  wait_seconds_ += seconds_between(start, Clock::now());
  queue_.push_back(Pending{frame, std::move(path), std::move(image)});
  ready_.notify_one();
}

image::Image FrameWriter::spare_image() {
  std::lock_guard lock(mutex_);
  if (spare_.empty()) return {};
  image::Image image = std::move(spare_.back());
  spare_.pop_back();
  return image;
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
    const Clock::time_point start = Clock::now();
    try {
      image::OutputMetadata metadata = metadata_;
      metadata.frame = pending.frame;
      image::write_image(pending.image, pending.path, metadata, compression_);
      encode_seconds_ += seconds_between(start, Clock::now());
      ++written_;
      if (written_callback_) written_callback_(pending.frame, pending.path);
      std::lock_guard lock(mutex_);
      if (spare_.size() < capacity) spare_.push_back(std::move(pending.image));
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      error_ = e.what();
      failed_ = true;
      space_.notify_all();
    }
  }
}

}  // namespace pace::sequence
