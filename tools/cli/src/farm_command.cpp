// `pace farm`: a sequence rendered as a scheduler's job array (Slurm; pace/farm/farm_queue.h), then
// checked, and re-run where frames are missing. Every task is this pace binary running `pace render
// --frames CHUNK --skip-existing`, so a farm renders exactly what one machine would.
//
//   pace farm submit SCENE --chunk N -o PATTERN [render options] [--wait] [--json]
//   pace farm status JOB_DIR [--json]        frames from the disk, chunks from the queue
//   pace farm resubmit JOB_DIR [--wait] [--json]
//   pace farm cancel JOB_DIR
//   pace farm check JOB_DIR                  what the assemble job runs

#include <algorithm>
#include <cstdio>
#include <exception>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <fmt/ranges.h>

#include "pace/base/input_error.h"
#include "pace/cli/command.h"
#include "pace/cli/render_options.h"
#include "pace/farm/farm_status.h"
#include "pace/farm/farm_submit.h"
#include "pace/image/frame_list.h"
#include "pace/image/frame_pattern.h"
#include "pace/pictures/animated_gif.h"
#include "pace/pictures/contact_sheet.h"
#include "pace/sequence/output_files.h"

namespace pace::cli {
namespace {

struct FarmCommandOptions {
  farm::FarmSubmitOptions submit;
  std::string job_dir;
  bool wait = false;
  bool json = false;
};

// Submits the chunks `indices`, says what went where, and waits if asked.
int submit_and_report(farm::FarmJob& job, farm::FarmQueue& queue, const std::vector<int>& indices,
                      const FarmCommandOptions& options) {
  const farm::FarmSubmission& submission = farm::submit_chunks(job, queue, indices);
  if (options.json) {
    fmt::print("{}\n", farm::submission_json(job, &submission).dump());
  } else {
    std::vector<int> frames;
    for (const int index : submission.chunks) {
      const auto& chunk = job.chunks.at(static_cast<std::size_t>(index)).frames;
      frames.insert(frames.end(), chunk.begin(), chunk.end());
    }
    std::sort(frames.begin(), frames.end());
    fmt::print("array job {}: frames {} in {} chunk{} of up to {}; assemble job {}\njob folder: {}\n",
               submission.array_job, image::format_frame_list(frames), submission.chunks.size(),
               submission.chunks.size() == 1 ? "" : "s", job.chunk_size, submission.assemble_job,
               job.directory.string());
  }
  std::fflush(stdout);
  if (!options.wait) return exit_ok;
  return farm::wait_for_farm_job(job, queue) ? exit_ok : exit_failure;
}

int run_submit(const FarmCommandOptions& options) {
  const auto queue = farm::make_farm_queue("slurm");
  farm::FarmJob job = farm::create_farm_job(options.submit, *queue);
  std::vector<int> all(job.chunks.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return submit_and_report(job, *queue, all, options);
}

int run_status(const FarmCommandOptions& options) {
  const farm::FarmJob job = farm::read_farm_job(options.job_dir);
  const auto queue = farm::make_farm_queue(job.scheduler);
  const farm::FarmStatus status = farm::farm_status(job, *queue);
  if (options.json) {
    fmt::print("{}\n", farm::status_json(status).dump());
  } else {
    fmt::print("{}", farm::status_text(job, status));
  }
  return status.complete() ? exit_ok : exit_failure;
}

int run_resubmit(const FarmCommandOptions& options) {
  farm::FarmJob job = farm::read_farm_job(options.job_dir);
  const auto queue = farm::make_farm_queue(job.scheduler);
  queue->check_reachable();
  const farm::FarmStatus status = farm::farm_status(job, *queue);
  // Without the queue's word a running chunk would look missing and be rendered twice.
  if (!status.queue_error.empty()) throw std::runtime_error("cannot ask the queue: " + status.queue_error);
  std::vector<int> again;
  std::vector<int> live;  // chunks with missing frames whose task is still queued or running
  for (const farm::ChunkStatus& chunk : status.chunks) {
    if (chunk.missing.empty()) continue;
    const bool queued = chunk.state == farm::ChunkState::pending || chunk.state == farm::ChunkState::running;
    (queued ? live : again).push_back(chunk.index);
  }
  if (!live.empty()) {
    fmt::print(stderr, "pace farm resubmit: chunks {} are still queued or running; not resubmitted\n",
               image::format_frame_list(live));
  }
  if (again.empty()) {
    if (options.json) {
      fmt::print("{}\n", farm::submission_json(job, nullptr).dump());
    } else {
      fmt::print("{}\n", status.complete() ? "nothing missing: every frame is complete" : "nothing to resubmit");
    }
    return exit_ok;
  }
  farm::write_job_scripts(job, *queue);  // in case someone removed them
  return submit_and_report(job, *queue, again, options);
}

int run_cancel(const FarmCommandOptions& options) {
  const farm::FarmJob job = farm::read_farm_job(options.job_dir);
  const auto queue = farm::make_farm_queue(job.scheduler);
  const auto live = [](farm::QueueState state) {
    return state == farm::QueueState::pending || state == farm::QueueState::running;
  };
  std::vector<std::string> jobs;
  for (const farm::FarmSubmission& submission : job.submissions) {
    const auto tasks = queue->query_array(submission.array_job);
    if (std::any_of(tasks.begin(), tasks.end(), [&](const auto& task) { return live(task.second.state); })) {
      jobs.push_back(submission.array_job);
    }
    if (live(queue->query_job(submission.assemble_job).state)) jobs.push_back(submission.assemble_job);
  }
  if (jobs.empty()) {
    fmt::print("nothing to cancel: no job of {} is queued or running\n", job.directory.string());
    return exit_ok;
  }
  queue->cancel(jobs);
  fmt::print("cancelled job{} {}\n", jobs.size() == 1 ? "" : "s", fmt::join(jobs, ", "));
  return exit_ok;
}

std::vector<pictures::SequenceFrame> job_frames(const farm::FarmJob& job) {
  std::vector<pictures::SequenceFrame> frames;
  for (const int frame : job.frames()) frames.push_back({frame, image::expand_frame_pattern(job.output, frame)});
  return frames;
}

int run_check(const FarmCommandOptions& options) {
  const farm::FarmJob job = farm::read_farm_job(options.job_dir);
  const std::vector<int> frames = job.frames();
  const std::vector<int> missing = sequence::frames_missing_on_disk(job.output, frames);
  if (!missing.empty()) {
    fmt::print(stderr, "pace farm check: {} of {} frames missing or unreadable: {}\n", missing.size(), frames.size(),
               image::format_frame_list(missing));
    return exit_failure;
  }
  fmt::print("pace farm check: all {} frames of {} complete\n", frames.size(), job.output);
  if (!job.sheet.empty()) {
    pictures::make_contact_sheet(job_frames(job)).write(job.sheet);
    fmt::print("contact sheet: {}\n", job.sheet);
  }
  if (!job.gif.empty()) {
    pictures::write_animated_gif(job_frames(job), job.gif, job.gif_fps);
    fmt::print("GIF: {}\n", job.gif);
  }
  return exit_ok;
}

CLI::App* add_job_dir_command(CLI::App& farm, const char* name, const char* description, FarmCommandOptions& options) {
  CLI::App* command = farm.add_subcommand(name, description);
  command->add_option("job_dir", options.job_dir, "The job folder that `pace farm submit` printed")->required();
  return command;
}

}  // namespace

void add_farm_command(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<FarmCommandOptions>();
  CLI::App* farm = app.add_subcommand("farm", "Render a sequence on a cluster's scheduler (Slurm), check and resubmit");
  farm->require_subcommand(1);
  const auto on = [&action, options](CLI::App* command, const char* name, int (*run)(const FarmCommandOptions&)) {
    command->callback([&action, options, name, run] {
      action = [options, name, run] { return run_action(fmt::format("farm {}", name), [&] { return run(*options); }); };
    });
  };

  CLI::App* submit = farm->add_subcommand("submit", "Submit a scene as a job array, one task per chunk of frames");
  add_render_options(*submit, options->submit.render);
  submit->add_option("--chunk", options->submit.chunk_size, "Frames per task")->required();
  submit->add_option("--max-running", options->submit.max_running, "At most this many tasks at once (0: no limit)");
  submit->add_option("--partition", options->submit.partition, "Slurm partition (default: the cluster's)");
  submit->add_option("--time", options->submit.time_limit, "Time limit per task, in sbatch's syntax (e.g. 30:00)");
  submit
      ->add_option("--sbatch-arg", options->submit.scheduler_arguments,
                   "An sbatch option for every job, e.g. --sbatch-arg=--account=anim (repeatable)")
      ->allow_extra_args(false);
  submit->add_option("--sheet", options->submit.sheet, "Contact sheet (PNG) the assemble job makes");
  submit->add_option("--gif", options->submit.gif, "Animated GIF the assemble job makes (at the scene's fps)");
  submit->add_option("--job-dir", options->submit.job_dir,
                     "Job folder (default: <output folder>/.pace-farm/<scene>-<time>)");
  submit->add_flag("--wait", options->wait, "Wait for the assemble job; exit 0 if every frame is there, 1 if not");
  submit->add_flag("--json", options->json, "Print the job folder, job ids and chunks as JSON");
  on(submit, "submit", run_submit);

  CLI::App* status =
      add_job_dir_command(*farm, "status", "Frames done, each chunk's state, failed chunks' logs", *options);
  status->add_flag("--json", options->json, "Print the status as JSON");
  on(status, "status", run_status);

  CLI::App* resubmit =
      add_job_dir_command(*farm, "resubmit", "Submit again just the chunks that hold missing frames", *options);
  resubmit->add_flag("--wait", options->wait, "Wait for the assemble job; exit 0 if every frame is there, 1 if not");
  resubmit->add_flag("--json", options->json, "Print the job folder, job ids and chunks as JSON");
  on(resubmit, "resubmit", run_resubmit);

  on(add_job_dir_command(*farm, "cancel", "Cancel the job's array and assemble jobs", *options), "cancel", run_cancel);
  on(add_job_dir_command(*farm, "check", "Check every frame is complete, make the sheet / GIF (the assemble job)",
                         *options),
     "check", run_check);
}

}  // namespace pace::cli
