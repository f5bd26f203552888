#pragma once
// A farm job as its folder holds it: job.json (the scene, the render command, the chunks and every
// submission's job ids), the scheduler's two scripts and logs/. `pace farm submit` writes it; status,
// resubmit, cancel and check read it, so a job can be followed from any machine that sees the folder.

#include <filesystem>
#include <string>
#include <vector>

#include "pace/farm/farm_chunks.h"
#include "pace/farm/farm_queue.h"

namespace pace::farm {

// One trip to the queue: an array of some chunks and the assemble job after it.
struct FarmSubmission {
  std::string array_job;
  std::string assemble_job;
  std::vector<int> chunks;  // the chunk indices the array renders (= its task ids)
  std::string submitted;    // local time, "2025-03-01T14:02:11"
};

struct FarmJob {
  std::filesystem::path directory;  // the job folder (not stored: job.json is read wherever it is)
  std::string scheduler = "slurm";
  std::string scene;   // as the user named it
  std::string output;  // the output pattern, absolute
  int chunk_size = 1;
  std::vector<FarmChunk> chunks;
  ArrayCommand task;                          // `pace render … --frames CHUNK --skip-existing` per chunk
  std::vector<std::string> assemble;          // `pace farm check JOB_DIR`
  JobRequest request;                         // name, working directory, partition, time, extra arguments
  int max_running = 0;                        // 0: no limit
  std::string array_script, assemble_script;  // file names in `directory`
  std::string sheet, gif;                     // absolute paths, or empty when not asked for
  double gif_fps = 24;
  std::vector<FarmSubmission> submissions;  // oldest first

  [[nodiscard]] std::vector<int> frames() const;  // every frame of every chunk, ascending
  [[nodiscard]] std::filesystem::path log_directory() const { return directory / "logs"; }
  // The JobRequest with this folder's log directory.
  [[nodiscard]] JobRequest job_request() const;
  // The latest submission that rendered chunk `index`, or null when none did.
  [[nodiscard]] const FarmSubmission* latest_submission_of(int index) const;
};

inline constexpr const char* farm_job_file = "job.json";

// Writes `directory`/job.json atomically.
void write_farm_job(const FarmJob& job);

// Reads `directory`/job.json. Throws base::InputError naming the file and the key when the folder
// holds no job or job.json is malformed.
FarmJob read_farm_job(const std::filesystem::path& directory);

// <output folder>/.pace-farm/<scene name>-<YYYYmmdd-HHMMSS>, with -2, -3, … when that exists.
std::filesystem::path default_job_directory(const std::string& output_pattern, const std::string& scene_file);

// Local time now, "2025-03-01T14:02:11" (strftime's `format`).
std::string local_time_text(const char* format = "%Y-%m-%dT%H:%M:%S");

}  // namespace pace::farm
