#include "pace/farm/farm_job.h"

#include <algorithm>
#include <ctime>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <system_error>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "pace/base/atomic_file.h"
#include "pace/base/input_error.h"
#include "pace/image/frame_list.h"
#include "pace/image/frame_pattern.h"

namespace pace::farm {
namespace fs = std::filesystem;
using base::InputError;
using nlohmann::ordered_json;
namespace {

constexpr int job_file_version = 1;

ordered_json submission_json(const FarmSubmission& submission) {
  return {{"array_job", submission.array_job},
          {"assemble_job", submission.assemble_job},
          {"chunks", image::format_frame_list(submission.chunks)},
          {"submitted", submission.submitted}};
}

// Reads job.json with each key checked, so an edited or damaged file is named precisely.
class JobReader {
 public:
  explicit JobReader(fs::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const {
    throw InputError(fmt::format("{}: {}: {}", file_.string(), pointer, what));
  }

  const ordered_json& at(const ordered_json& object, const std::string& pointer, const char* key) const {
    if (!object.is_object() || !object.contains(key)) fail(pointer + "/" + key, "missing");
    return object[key];
  }

  template <typename T>
  T get(const ordered_json& object, const std::string& pointer, const char* key) const {
    const ordered_json& value = at(object, pointer, key);
    try {
      return value.get<T>();
    } catch (const nlohmann::json::exception&) {
      fail(pointer + "/" + key, fmt::format("unexpected {} {}", value.type_name(), value.dump()));
    }
  }

  std::vector<int> frame_list(const ordered_json& object, const std::string& pointer, const char* key) const {
    const auto text = get<std::string>(object, pointer, key);
    try {
      return image::parse_frame_list(text);
    } catch (const base::InputError& e) {
      fail(pointer + "/" + key, e.what());
    }
  }

 private:
  fs::path file_;
};

}  // namespace

std::vector<int> FarmJob::frames() const {
  std::vector<int> all;
  for (const FarmChunk& chunk : chunks) all.insert(all.end(), chunk.frames.begin(), chunk.frames.end());
  std::sort(all.begin(), all.end());
  return all;
}

JobRequest FarmJob::job_request() const {
  JobRequest result = request;
  result.log_directory = log_directory();
  return result;
}

const FarmSubmission* FarmJob::latest_submission_of(int index) const {
  for (auto it = submissions.rbegin(); it != submissions.rend(); ++it) {
    if (std::find(it->chunks.begin(), it->chunks.end(), index) != it->chunks.end()) return &*it;
  }
  return nullptr;
}

void write_farm_job(const FarmJob& job) {
  ordered_json chunks = ordered_json::array();
  for (const FarmChunk& chunk : job.chunks) {
    chunks.push_back({{"index", chunk.index}, {"frames", image::format_frame_list(chunk.frames)}});
  }
  ordered_json submissions = ordered_json::array();
  for (const FarmSubmission& submission : job.submissions) submissions.push_back(submission_json(submission));
  const FarmSubmission latest = job.submissions.empty() ? FarmSubmission{} : job.submissions.back();
  const ordered_json document = {
      {"pace_farm_job", job_file_version},
      {"scheduler", job.scheduler},
      {"scene", job.scene},
      {"output", job.output},
      {"frames", image::format_frame_list(job.frames())},
      {"chunk_size", job.chunk_size},
      {"chunks", chunks},
      {"task_command", job.task.command},
      {"task_argument", job.task.task_argument},
      {"assemble_command", job.assemble},
      {"job_name", job.request.name},
      {"description", job.request.description},
      {"working_directory", job.request.working_directory.string()},
      {"partition", job.request.partition},
      {"time_limit", job.request.time_limit},
      {"scheduler_arguments", job.request.scheduler_arguments},
      {"max_running", job.max_running},
      {"array_script", job.array_script},
      {"assemble_script", job.assemble_script},
      {"sheet", job.sheet},
      {"gif", job.gif},
      {"gif_fps", job.gif_fps},
      // The latest submission's jobs, for a person reading the file; every submission below.
      {"array_job", latest.array_job},
      {"assemble_job", latest.assemble_job},
      {"submissions", submissions},
  };
  const std::string text = document.dump(2) + "\n";
  base::write_file_atomically(job.directory / farm_job_file,
                              {reinterpret_cast<const unsigned char*>(text.data()), text.size()});
}

FarmJob read_farm_job(const fs::path& directory) {
  const fs::path file = directory / farm_job_file;
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(
        fmt::format("{}: cannot be read (is {} a pace farm job folder?)", file.string(), directory.string()));
  ordered_json document;
  try {
    document = ordered_json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(fmt::format("{}: not JSON: {}", file.string(), e.what()));
  }
  const JobReader read(file);
  if (read.get<int>(document, "", "pace_farm_job") != job_file_version) {
    read.fail("/pace_farm_job", fmt::format("expected version {}", job_file_version));
  }
  FarmJob job;
  job.directory = fs::absolute(directory).lexically_normal();
  job.scheduler = read.get<std::string>(document, "", "scheduler");
  job.scene = read.get<std::string>(document, "", "scene");
  job.output = read.get<std::string>(document, "", "output");
  job.chunk_size = read.get<int>(document, "", "chunk_size");
  const ordered_json& chunks = read.at(document, "", "chunks");
  if (!chunks.is_array() || chunks.empty()) read.fail("/chunks", "expected a non-empty array");
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    const std::string pointer = fmt::format("/chunks/{}", i);
    FarmChunk chunk{read.get<int>(chunks[i], pointer, "index"), read.frame_list(chunks[i], pointer, "frames")};
    if (chunk.index != static_cast<int>(i)) read.fail(pointer + "/index", fmt::format("expected {}", i));
    job.chunks.push_back(std::move(chunk));
  }
  job.task.command = read.get<std::vector<std::string>>(document, "", "task_command");
  job.task.task_argument = read.get<std::size_t>(document, "", "task_argument");
  if (job.task.task_argument >= job.task.command.size()) read.fail("/task_argument", "past the end of task_command");
  for (const FarmChunk& chunk : job.chunks) job.task.task_values.push_back(image::format_frame_list(chunk.frames));
  job.assemble = read.get<std::vector<std::string>>(document, "", "assemble_command");
  job.request.name = read.get<std::string>(document, "", "job_name");
  job.request.description = read.get<std::string>(document, "", "description");
  job.request.working_directory = read.get<std::string>(document, "", "working_directory");
  job.request.partition = read.get<std::string>(document, "", "partition");
  job.request.time_limit = read.get<std::string>(document, "", "time_limit");
  job.request.scheduler_arguments = read.get<std::vector<std::string>>(document, "", "scheduler_arguments");
  job.max_running = read.get<int>(document, "", "max_running");
  job.array_script = read.get<std::string>(document, "", "array_script");
  job.assemble_script = read.get<std::string>(document, "", "assemble_script");
  job.sheet = read.get<std::string>(document, "", "sheet");
  job.gif = read.get<std::string>(document, "", "gif");
  job.gif_fps = read.get<double>(document, "", "gif_fps");
  const ordered_json& submissions = read.at(document, "", "submissions");
  if (!submissions.is_array()) read.fail("/submissions", "expected an array");
  for (std::size_t i = 0; i < submissions.size(); ++i) {
    const std::string pointer = fmt::format("/submissions/{}", i);
    job.submissions.push_back({read.get<std::string>(submissions[i], pointer, "array_job"),
                               read.get<std::string>(submissions[i], pointer, "assemble_job"),
                               read.frame_list(submissions[i], pointer, "chunks"),
                               read.get<std::string>(submissions[i], pointer, "submitted")});
  }
  return job;
}

std::string local_time_text(const char* format) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char text[32];
  std::strftime(text, sizeof text, format, &local);
  return text;
}

fs::path default_job_directory(const std::string& output_pattern, const std::string& scene_file) {
  const fs::path first_frame = image::expand_frame_pattern(output_pattern, 0);
  const fs::path output_folder = fs::absolute(first_frame.parent_path().empty() ? "." : first_frame.parent_path());
  const fs::path base = output_folder.lexically_normal() / ".pace-farm" /
                        (fs::path(scene_file).stem().string() + "-" + local_time_text("%Y%m%d-%H%M%S"));
  fs::path candidate = base;
  for (int n = 2; fs::exists(candidate); ++n) candidate = base.string() + "-" + std::to_string(n);
  return candidate;
}

}  // namespace pace::farm
