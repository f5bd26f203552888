#include "pace/farm/farm_status.h"

#include <algorithm>
#include <deque>
#include <exception>
#include <fstream>
#include <map>

#include <fmt/core.h>

#include "pace/image/frame_list.h"
#include "pace/sequence/output_files.h"

namespace pace::farm {
namespace fs = std::filesystem;

const char* to_string(ChunkState state) noexcept {
  switch (state) {
    case ChunkState::done: return "done";
    case ChunkState::pending: return "pending";
    case ChunkState::running: return "running";
    case ChunkState::failed: return "failed";
    case ChunkState::cancelled: return "cancelled";
    case ChunkState::missing: break;
  }
  return "missing";
}

ChunkState chunk_state(bool frames_complete, QueueState task) noexcept {
  // A live task comes first: a running chunk may already have all its frames but not be finished.
  if (task == QueueState::pending) return ChunkState::pending;
  if (task == QueueState::running) return ChunkState::running;
  if (frames_complete) return ChunkState::done;
  if (task == QueueState::failed) return ChunkState::failed;
  if (task == QueueState::cancelled) return ChunkState::cancelled;
  return ChunkState::missing;  // completed but frames deleted since, or the queue forgot it
}

FarmStatus farm_status(const FarmJob& job, const FarmQueue& queue) {
  FarmStatus status;
  const JobRequest request = job.job_request();
  // One question to the queue per array job, however many chunks it holds.
  std::map<std::string, std::map<int, QueueStatus>> arrays;
  const auto task_status = [&](const FarmSubmission& submission, int index) -> QueueStatus {
    if (!status.queue_error.empty()) return {};
    auto found = arrays.find(submission.array_job);
    if (found == arrays.end()) {
      try {
        found = arrays.emplace(submission.array_job, queue.query_array(submission.array_job)).first;
      } catch (const std::exception& e) {
        status.queue_error = e.what();
        return {};
      }
    }
    const auto task = found->second.find(index);
    return task == found->second.end() ? QueueStatus{} : task->second;
  };

  for (const FarmChunk& chunk : job.chunks) {
    ChunkStatus entry;
    entry.index = chunk.index;
    entry.frames = image::format_frame_list(chunk.frames);
    entry.missing = sequence::frames_missing_on_disk(job.output, chunk.frames);
    QueueStatus task;
    if (const FarmSubmission* submission = job.latest_submission_of(chunk.index)) {
      task = task_status(*submission, chunk.index);
      entry.log = queue.task_log(request, submission->array_job, chunk.index);
    }
    entry.state = chunk_state(entry.missing.empty(), task.state);
    entry.queue_detail = task.detail;
    status.frames_total += static_cast<int>(chunk.frames.size());
    status.frames_done += static_cast<int>(chunk.frames.size() - entry.missing.size());
    status.missing.insert(status.missing.end(), entry.missing.begin(), entry.missing.end());
    status.chunks.push_back(std::move(entry));
  }
  std::sort(status.missing.begin(), status.missing.end());
  if (!job.submissions.empty() && status.queue_error.empty()) {
    try {
      status.assemble = queue.query_job(job.submissions.back().assemble_job);
    } catch (const std::exception& e) {
      status.queue_error = e.what();
    }
  }
  return status;
}

nlohmann::ordered_json status_json(const FarmStatus& status) {
  nlohmann::ordered_json chunks = nlohmann::ordered_json::array();
  for (const ChunkStatus& chunk : status.chunks) {
    chunks.push_back({{"index", chunk.index}, {"frames", chunk.frames}, {"state", to_string(chunk.state)}});
  }
  return {{"frames_total", status.frames_total},
          {"frames_done", status.frames_done},
          {"missing", status.missing},
          {"chunks", chunks}};
}

std::string tail_of_file(const fs::path& file, int lines) {
  std::ifstream in(file);
  std::deque<std::string> last;
  for (std::string line; std::getline(in, line);) {
    last.push_back(std::move(line));
    if (static_cast<int>(last.size()) > lines) last.pop_front();
  }
  std::string text;
  for (const std::string& line : last) text += line + "\n";
  return text;
}

std::string status_text(const FarmJob& job, const FarmStatus& status, int tail_lines) {
  std::string text =
      fmt::format("{}: {} of {} frames done", job.directory.string(), status.frames_done, status.frames_total);
  if (!status.missing.empty()) text += fmt::format("; missing {}", image::format_frame_list(status.missing));
  text += "\n";

  std::map<ChunkState, int> counts;
  for (const ChunkStatus& chunk : status.chunks) ++counts[chunk.state];
  std::string summary;
  for (const auto& [state, count] : counts)
    summary += fmt::format("{}{} {}", summary.empty() ? "" : ", ", count, to_string(state));
  text += fmt::format("chunks: {} ({} frames each)\n", summary, job.chunk_size);

  for (const ChunkStatus& chunk : status.chunks) {
    if (chunk.state == ChunkState::done) continue;
    text += fmt::format("chunk {} (frames {}): {}", chunk.index, chunk.frames, to_string(chunk.state));
    if (!chunk.queue_detail.empty() && chunk.queue_detail != "PENDING" && chunk.queue_detail != "RUNNING") {
      text += fmt::format(" ({})", chunk.queue_detail);
    }
    if (!chunk.missing.empty() && chunk.state != ChunkState::pending) {
      text += fmt::format(", missing {}", image::format_frame_list(chunk.missing));
    }
    text += "\n";
    // The log says why: shown for failed chunks, and for missing ones whose task the queue forgot
    // (Slurm purges ended jobs after MinJobAge).
    const bool explain =
        chunk.state == ChunkState::failed || (chunk.state == ChunkState::missing && chunk.queue_detail.empty());
    if (explain && fs::exists(chunk.log)) {
      text += fmt::format("  last lines of {}:\n", chunk.log.string());
      const std::string tail = tail_of_file(chunk.log, tail_lines);
      std::size_t start = 0;
      while (start < tail.size()) {
        const std::size_t end = tail.find('\n', start);
        text += "  | " + tail.substr(start, end - start) + "\n";
        start = end + 1;
      }
    }
  }
  if (!job.submissions.empty()) {
    text += fmt::format("assemble job {}: {}\n", job.submissions.back().assemble_job, to_string(status.assemble.state));
  }
  if (!status.queue_error.empty())
    text += fmt::format("queue not reachable ({}): states from the disk only\n", status.queue_error);
  return text;
}

}  // namespace pace::farm
