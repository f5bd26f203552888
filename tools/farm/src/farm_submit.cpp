#include "pace/farm/farm_submit.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <system_error>
#include <thread>

#include <fmt/core.h>
#include <unistd.h>

#include "pace/base/input_error.h"
#include "pace/base/running_executable.h"
#include "pace/farm/farm_status.h"
#include "pace/image/frame_list.h"
#include "pace/pictures/animated_gif.h"

namespace pace::farm {
namespace fs = std::filesystem;
using base::InputError;
namespace {

// A file the assemble job will write: its extension and a folder it can write to, checked now.
std::string checked_output_file(const std::string& path, const char* extension, const char* option) {
  if (path.empty()) return {};
  const fs::path file = fs::absolute(path).lexically_normal();
  if (file.extension() != extension) {
    throw InputError(fmt::format("{} \"{}\": expected a {} file name", option, path, extension));
  }
  std::error_code error;
  fs::create_directories(file.parent_path(), error);
  if (error || ::access(file.parent_path().c_str(), W_OK | X_OK) != 0) {
    throw InputError(
        fmt::format("{} \"{}\": folder \"{}\" is not writable", option, path, file.parent_path().string()));
  }
  return file.string();
}

// The job folder: the one asked for (which must not hold a job yet), or the default one.
fs::path job_folder(const std::string& asked, const std::string& output, const std::string& scene_file) {
  if (asked.empty()) return default_job_directory(output, scene_file);
  const fs::path folder = fs::absolute(asked).lexically_normal();
  if (fs::exists(folder / farm_job_file)) {
    throw InputError(fmt::format("--job-dir \"{}\" already holds a farm job ({})", asked, farm_job_file));
  }
  return folder;
}

// The pace binary running now, by absolute path: every task runs the same build.
std::string this_executable() { return base::running_executable().string(); }

void check_limits(const FarmSubmitOptions& options) {
  if (options.chunk_size < 1)
    throw InputError(fmt::format("--chunk {}: expected at least 1 frame", options.chunk_size));
  if (options.max_running < 0) {
    throw InputError(fmt::format("--max-running {}: expected 0 (no limit) or more", options.max_running));
  }
  // Each goes on a line of its own in the scripts (#SBATCH ARG): one option, not a command.
  for (const std::string& argument : options.scheduler_arguments) {
    if (argument.size() < 2 || argument.front() != '-' || argument.find_first_of("\n\r") != std::string::npos) {
      throw InputError(
          fmt::format("--sbatch-arg \"{}\": expected one option, such as --sbatch-arg=--account=anim", argument));
    }
  }
}

}  // namespace

FarmJob create_farm_job(const FarmSubmitOptions& options, const FarmQueue& queue) {
  check_limits(options);
  const sequence::PreparedRender prepared =
      sequence::prepare_render(options.render);  // the scene and every render option
  FarmJob job;
  job.scheduler = queue.name();
  job.scene = prepared.job.scene_label;
  job.output = fs::absolute(prepared.job.pattern).lexically_normal().string();
  job.chunk_size = options.chunk_size;
  job.chunks = split_into_chunks(prepared.job.frames, options.chunk_size);
  job.max_running = options.max_running;
  job.sheet = checked_output_file(options.sheet, ".png", "--sheet");
  job.gif = checked_output_file(options.gif, ".gif", "--gif");
  job.gif_fps = prepared.scene.fps;
  if (!job.gif.empty()) pictures::check_gif_fps(job.gif_fps);
  queue.check_reachable();

  job.directory = job_folder(options.job_dir, job.output, prepared.scene_file);
  const std::string pace = this_executable();
  sequence::RenderRequest task = options.render;
  task.skip_existing = true;  // a re-run task renders only what is missing
  job.task.command = {pace, "render"};
  constexpr const char* placeholder = "CHUNK";
  for (const std::string& argument : sequence::render_arguments(task, placeholder))
    job.task.command.push_back(argument);
  job.task.task_argument = static_cast<std::size_t>(
      std::find(job.task.command.begin(), job.task.command.end(), placeholder) - job.task.command.begin());
  for (const FarmChunk& chunk : job.chunks) job.task.task_values.push_back(image::format_frame_list(chunk.frames));
  job.assemble = {pace, "farm", "check", job.directory.string()};

  const std::string stem = fs::path(prepared.scene_file).stem().string();
  job.request.name = "pace-" + stem;
  job.request.working_directory = fs::current_path();
  job.request.partition = options.partition;
  job.request.time_limit = options.time_limit;
  job.request.scheduler_arguments = options.scheduler_arguments;
  job.request.description = fmt::format(
      "pace farm: {}, frames {} in {} chunks of {}, to {}\nWritten by `pace farm submit` on {}; job folder {}",
      job.scene, image::format_frame_list(prepared.job.frames), job.chunks.size(), job.chunk_size, job.output,
      local_time_text(), job.directory.string());
  job.array_script = "render" + queue.script_extension();
  job.assemble_script = "assemble" + queue.script_extension();

  std::error_code error;
  fs::create_directories(job.log_directory(), error);
  if (error) {
    throw InputError(fmt::format("job folder \"{}\" cannot be created: {}", job.directory.string(), error.message()));
  }
  write_job_scripts(job, queue);
  write_farm_job(job);
  return job;
}

void write_job_scripts(const FarmJob& job, const FarmQueue& queue) {
  const JobRequest request = job.job_request();
  queue.write_array_script(job.directory / job.array_script, request, job.task, job.max_running);
  JobRequest assemble = request;
  assemble.name += "-assemble";
  assemble.description = fmt::format(
      "pace farm: checks that every frame of {} is complete{}; fails listing the missing ones.\n"
      "Submitted to run after the render array: sbatch --dependency=afterany:ARRAY_JOB {}",
      job.output, job.sheet.empty() && job.gif.empty() ? "" : ", then makes the contact sheet / GIF",
      job.assemble_script);
  queue.write_job_script(job.directory / job.assemble_script, assemble, job.assemble);
}

const FarmSubmission& submit_chunks(FarmJob& job, FarmQueue& queue, const std::vector<int>& indices) {
  FarmSubmission submission;
  submission.chunks = indices;
  submission.submitted = local_time_text();
  submission.array_job = queue.submit_array(job.directory / job.array_script, indices, job.max_running);
  try {
    submission.assemble_job = queue.submit_after(job.directory / job.assemble_script, submission.array_job);
  } catch (const std::exception&) {
    queue.cancel({submission.array_job});  // no half-submitted job left behind
    throw;
  }
  job.submissions.push_back(std::move(submission));
  write_farm_job(job);
  return job.submissions.back();
}

nlohmann::ordered_json submission_json(const FarmJob& job, const FarmSubmission* submission) {
  nlohmann::ordered_json chunks = nlohmann::ordered_json::array();
  nlohmann::ordered_json result = {
      {"job_dir", job.directory.string()}, {"array_job", nullptr}, {"assemble_job", nullptr}};
  if (submission != nullptr) {
    result["array_job"] = submission->array_job;
    result["assemble_job"] = submission->assemble_job;
    for (const int index : submission->chunks) {
      chunks.push_back({{"index", index}, {"frames", image::format_frame_list(job.chunks.at(index).frames)}});
    }
  }
  result["chunks"] = chunks;
  return result;
}

bool wait_for_farm_job(const FarmJob& job, const FarmQueue& queue) {
  if (job.submissions.empty()) return false;
  const std::string& assemble = job.submissions.back().assemble_job;
  // Poll the queue, not the disk (reading every frame is the slow part): every tenth of the time
  // waited so far, between half a second and ten seconds, so a short job is not kept waiting and a
  // long one does not pester the controller.
  const auto started = std::chrono::steady_clock::now();
  std::string last_error;
  while (true) {
    try {
      const QueueState state = queue.query_job(assemble).state;
      if (state != QueueState::pending && state != QueueState::running) break;
      last_error.clear();
    } catch (const std::exception& e) {
      if (last_error != e.what()) fmt::print(stderr, "pace farm: waiting: {}\n", e.what());
      last_error = e.what();
    }
    const auto waited = std::chrono::steady_clock::now() - started;
    std::this_thread::sleep_for(std::clamp<std::chrono::steady_clock::duration>(
        waited / 10, std::chrono::milliseconds(500), std::chrono::seconds(10)));
  }
  const FarmStatus status = farm_status(job, queue);
  const bool assembled = (job.sheet.empty() || fs::exists(job.sheet)) && (job.gif.empty() || fs::exists(job.gif));
  if (status.complete() && assembled) {
    fmt::print(stderr, "pace farm: all {} frames complete\n", status.frames_total);
    return true;
  }
  fmt::print(stderr, "{}", status_text(job, status));
  if (status.complete()) fmt::print(stderr, "pace farm: the assemble job did not write the sheet / GIF; see logs/\n");
  return false;
}

}  // namespace pace::farm
