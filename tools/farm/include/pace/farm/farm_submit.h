#pragma once
// Handing a sequence to the queue: every check first, then the job folder (job.json, the two
// scripts, logs/), then an array of chunks and an assemble job after it.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pace/farm/farm_job.h"
#include "pace/farm/farm_queue.h"
#include "pace/sequence/render_request.h"

namespace pace::farm {

struct FarmSubmitOptions {
  sequence::RenderRequest render;
  int chunk_size = 0;
  int max_running = 0;  // 0: no limit
  std::string partition;
  std::string time_limit;
  std::vector<std::string> scheduler_arguments;
  std::string sheet;    // contact sheet (PNG) the assemble job makes, or empty
  std::string gif;      // animated GIF the assemble job makes, or empty
  std::string job_dir;  // empty: default_job_directory()
};

// Checks the scene, every option, the output folder and the queue (throwing base::InputError with
// one line, before anything is written or submitted), then writes the job folder: job.json, the two
// scripts and logs/. Nothing is submitted yet.
FarmJob create_farm_job(const FarmSubmitOptions& options, const FarmQueue& queue);

// (Re)writes the job's two scripts from job.json's contents.
void write_job_scripts(const FarmJob& job, const FarmQueue& queue);

// Submits the chunks `indices` as a new array and an assemble job after it, and records the
// submission in job.json. If the assemble job cannot be submitted the array is cancelled. Throws
// std::runtime_error with the scheduler's message.
const FarmSubmission& submit_chunks(FarmJob& job, FarmQueue& queue, const std::vector<int>& indices);

// {"job_dir", "array_job", "assemble_job", "chunks": [{"index", "frames"}]} for `submission`
// (null jobs and no chunks when nothing was submitted).
nlohmann::ordered_json submission_json(const FarmJob& job, const FarmSubmission* submission);

// Waits until the latest assemble job has ended, then checks the disk: true when every frame is
// complete (and the sheet and GIF, if asked for, exist), false otherwise, with the status on stderr.
bool wait_for_farm_job(const FarmJob& job, const FarmQueue& queue);

}  // namespace pace::farm
