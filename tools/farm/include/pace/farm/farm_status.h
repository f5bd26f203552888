#pragma once
// What became of a farm job: frames from the disk (a truncated or unreadable frame is not done),
// each chunk's task from the queue, and the two put together.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pace/farm/farm_job.h"
#include "pace/farm/farm_queue.h"

namespace pace::farm {

// A chunk's state as `pace farm status` names it.
enum class ChunkState {
  done,       // every frame complete on disk (and no task of it still running)
  pending,    // queued
  running,    // its task runs
  failed,     // its task failed and frames are missing
  cancelled,  // its task was cancelled and frames are missing
  missing,    // frames are missing and the queue has no live task for it (purged, or deleted since)
};

const char* to_string(ChunkState state) noexcept;

// Disk and queue put together. A pure function, so the table of cases is tested without a cluster.
// `frames_complete`: every frame of the chunk is complete on disk; `task`: what the queue says of
// the chunk's latest task.
ChunkState chunk_state(bool frames_complete, QueueState task) noexcept;

struct ChunkStatus {
  int index = 0;
  std::string frames;  // "1-3"
  ChunkState state = ChunkState::missing;
  std::string queue_detail;   // the scheduler's word, e.g. "TIMEOUT"; empty when unknown
  std::vector<int> missing;   // its frames not complete on disk
  std::filesystem::path log;  // its latest task's log (may not exist)
};

struct FarmStatus {
  int frames_total = 0;
  int frames_done = 0;
  std::vector<int> missing;  // frames not complete on disk, ascending
  std::vector<ChunkStatus> chunks;
  QueueStatus assemble;     // the latest assemble job
  std::string queue_error;  // set when the queue could not be asked (states then unknown)

  [[nodiscard]] bool complete() const noexcept { return missing.empty(); }
};

// Reads every frame of `job` from the disk and asks `queue` about its latest jobs.
FarmStatus farm_status(const FarmJob& job, const FarmQueue& queue);

// {"frames_total", "frames_done", "missing": [frames], "chunks": [{"index", "frames", "state"}]}
nlohmann::ordered_json status_json(const FarmStatus& status);

// For people: frames done, chunks by state, and each failed chunk with the last `tail_lines` lines
// of its log.
std::string status_text(const FarmJob& job, const FarmStatus& status, int tail_lines = 10);

// The last `lines` lines of a text file (empty when it cannot be read).
std::string tail_of_file(const std::filesystem::path& file, int lines);

}  // namespace pace::farm
