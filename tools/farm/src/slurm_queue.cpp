#include "pace/farm/slurm_queue.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include <fmt/core.h>

#include "pace/base/atomic_file.h"
#include "pace/base/input_error.h"
#include "pace/farm/process.h"
#include "pace/image/frame_list.h"

namespace pace::farm {
namespace fs = std::filesystem;
using base::InputError;
namespace {

std::string trimmed(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  return std::string(text);
}

// The first non-empty line of a command's complaint, for a one-line message.
std::string first_line(const ProcessResult& result) {
  for (const std::string* text : {&result.err, &result.out}) {
    std::istringstream lines(*text);
    for (std::string line; std::getline(lines, line);) {
      if (!trimmed(line).empty()) return trimmed(line);
    }
  }
  return fmt::format("exit code {}", result.exit_code);
}

// Slurm reads its file names with %-patterns (%A, %a, %j); a literal % in a folder is %%.
std::string escape_percent(const std::string& path) {
  std::string escaped;
  for (const char c : path) escaped += c == '%' ? "%%" : std::string(1, c);
  return escaped;
}

// A value on an #SBATCH line: sbatch splits those lines at blanks unless the value is quoted.
std::string directive_value(const std::string& value) {
  if (value.find_first_of(" \t\"'") == std::string::npos) return value;
  return "\"" + value + "\"";
}

// Job names appear in squeue's narrow columns and in #SBATCH lines: letters, digits, . _ - only.
std::string job_name(const std::string& name) {
  std::string safe = name;
  for (char& c : safe) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') c = '_';
  }
  return safe.empty() ? "pace" : safe;
}

std::string log_file_name(const std::string& log_pattern, const std::string& job, int index) {
  std::string name = log_pattern;
  const auto replace = [&](std::string_view key, const std::string& value) {
    for (std::size_t at = name.find(key); at != std::string::npos; at = name.find(key, at + value.size())) {
      name.replace(at, key.size(), value);
    }
  };
  replace("%A", job);
  replace("%a", std::to_string(index));
  replace("%j", job);
  return name;
}

constexpr const char* task_log_pattern = "chunk-%a-job%A.log";
constexpr const char* job_log_pattern = "assemble-job%j.log";

// The #SBATCH lines every pace job has: name, working directory, log, partition, time, extras.
std::string directives(const JobRequest& request, const std::string& log_pattern) {
  std::string lines;
  const auto line = [&](const std::string& option) { lines += "#SBATCH " + option + "\n"; };
  line("--job-name=" + job_name(request.name));
  line("--chdir=" + directive_value(request.working_directory.string()));
  line("--output=" + directive_value(escape_percent(request.log_directory.string()) + "/" + log_pattern));
  if (!request.partition.empty()) line("--partition=" + directive_value(request.partition));
  if (!request.time_limit.empty()) line("--time=" + directive_value(request.time_limit));
  for (const std::string& argument : request.scheduler_arguments) line(argument);
  return lines;
}

std::string comment(const std::string& text) {
  std::string lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines += line.empty() ? "#\n" : "# " + line + "\n";
  return lines;
}

std::string command_line(const std::vector<std::string>& command) {
  std::string line;
  for (const std::string& argument : command) {
    if (!line.empty()) line += ' ';
    line += shell_quote(argument);
  }
  return line;
}

void write_script(const fs::path& script, const std::string& text) {
  base::write_file_atomically(script, {reinterpret_cast<const unsigned char*>(text.data()), text.size()});
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
}

}  // namespace

std::string parse_sbatch_job_id(const std::string& output) {
  const std::string text = trimmed(output.substr(0, output.find(';')));
  if (text.empty() || !std::all_of(text.begin(), text.end(), [](char c) { return std::isdigit(c); })) {
    throw std::runtime_error(fmt::format("sbatch printed no job id (\"{}\")", trimmed(output)));
  }
  return text;
}

QueueStatus slurm_state(const std::string& word) {
  // Slurm's job states (squeue(1), JOB STATE CODES); "CANCELLED by 0" and the like keep the first word.
  const std::string state = word.substr(0, word.find(' '));
  static const std::pair<const char*, QueueState> states[] = {
      {"PENDING", QueueState::pending},     {"CONFIGURING", QueueState::pending},
      {"REQUEUED", QueueState::pending},    {"REQUEUE_HOLD", QueueState::pending},
      {"REQUEUE_FED", QueueState::pending}, {"RESV_DEL_HOLD", QueueState::pending},
      {"SUSPENDED", QueueState::pending},   {"STOPPED", QueueState::pending},
      {"RESIZING", QueueState::running},    {"RUNNING", QueueState::running},
      {"COMPLETING", QueueState::running},  {"SIGNALING", QueueState::running},
      {"STAGE_OUT", QueueState::running},   {"COMPLETED", QueueState::completed},
      {"CANCELLED", QueueState::cancelled}, {"REVOKED", QueueState::cancelled},
      {"FAILED", QueueState::failed},       {"TIMEOUT", QueueState::failed},
      {"NODE_FAIL", QueueState::failed},    {"BOOT_FAIL", QueueState::failed},
      {"DEADLINE", QueueState::failed},     {"OUT_OF_MEMORY", QueueState::failed},
      {"PREEMPTED", QueueState::failed},    {"SPECIAL_EXIT", QueueState::failed},
  };
  for (const auto& [name, farm_state] : states) {
    if (state == name) return {farm_state, state};
  }
  return {QueueState::unknown, state};
}

std::map<int, QueueStatus> parse_squeue_tasks(const std::string& output) {
  std::map<int, QueueStatus> tasks;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t bar = line.find('|');
    if (bar == std::string::npos) continue;
    const std::string index = trimmed(std::string_view(line).substr(0, bar));
    const QueueStatus status = slurm_state(trimmed(std::string_view(line).substr(bar + 1)));
    if (index == "N/A") {
      tasks[0] = status;
    } else if (!index.empty() && std::all_of(index.begin(), index.end(), [](char c) { return std::isdigit(c); })) {
      tasks[std::stoi(index)] = status;
    }
  }
  return tasks;
}

std::string slurm_array_spec(const std::vector<int>& indices, int max_running) {
  // A frame list with Slurm's step separator ("0-20:2" where pace writes "0-20x2").
  std::string spec = image::format_frame_list(indices);
  std::replace(spec.begin(), spec.end(), 'x', ':');
  if (max_running > 0) spec += fmt::format("%{}", max_running);
  return spec;
}

std::string shell_quote(const std::string& argument) {
  const bool safe = !argument.empty() && std::all_of(argument.begin(), argument.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) ||
           std::string_view("_./=:,+-@%").find(c) != std::string_view::npos;
  });
  if (safe) return argument;
  std::string quoted = "'";
  for (const char c : argument) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

void SlurmQueue::check_reachable() const {
  for (const char* program : {"sbatch", "squeue", "scancel", "scontrol"}) {
    if (!on_path(program)) {
      throw InputError(fmt::format("Slurm is not reachable: {} is not on PATH (install slurm-client)", program));
    }
  }
  // Slurm's commands retry for a minute when their configuration file is missing; say so at once.
  const char* configured = std::getenv("SLURM_CONF");
  if (configured != nullptr && !fs::is_regular_file(configured)) {
    throw InputError(fmt::format("Slurm is not reachable: SLURM_CONF \"{}\" is not a file", configured));
  }
  const ProcessResult ping = run_process({"scontrol", "ping"});
  if (ping.exit_code != 0 || ping.out.find("UP") == std::string::npos) {
    throw InputError(fmt::format("Slurm is not reachable: scontrol ping: {}", first_line(ping)));
  }
}

void SlurmQueue::write_array_script(const fs::path& script, const JobRequest& request, const ArrayCommand& command,
                                    int max_running) const {
  if (command.task_argument >= command.command.size() || command.task_values.empty()) {
    throw std::invalid_argument("write_array_script: no task argument or no tasks");
  }
  std::vector<int> indices(command.task_values.size());
  for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = static_cast<int>(i);
  const std::string variable = job_name(command.value_name);
  std::vector<std::string> argv = command.command;
  argv[command.task_argument] = "@TASK@";
  std::string exec = "exec " + command_line(argv);
  exec.replace(exec.find("@TASK@"), 6, "\"$" + variable + "\"");

  std::string text = "#!/bin/bash\n" + comment(request.description);
  text +=
      comment(fmt::format("Array task i runs task i below. Submit it by hand with `sbatch {}` (every task), or\n"
                          "`sbatch --array=1,4 {}` for some of them.",
                          script.filename().string(), script.filename().string()));
  text += directives(request, task_log_pattern);
  text += "#SBATCH --array=" + slurm_array_spec(indices, max_running) + "\n";
  text += "set -eu\ncase \"${SLURM_ARRAY_TASK_ID:?submit this script with sbatch}\" in\n";
  for (std::size_t i = 0; i < command.task_values.size(); ++i) {
    text += fmt::format("  {}) {}={} ;;\n", i, variable, shell_quote(command.task_values[i]));
  }
  text += fmt::format("  *) echo \"no task $SLURM_ARRAY_TASK_ID in this array (0-{})\" >&2; exit 2 ;;\nesac\n",
                      command.task_values.size() - 1);
  text += exec + "\n";
  write_script(script, text);
}

void SlurmQueue::write_job_script(const fs::path& script, const JobRequest& request,
                                  const std::vector<std::string>& command) const {
  std::string text = "#!/bin/bash\n" + comment(request.description);
  text += directives(request, job_log_pattern);
  text += "exec " + command_line(command) + "\n";
  write_script(script, text);
}

std::string SlurmQueue::submit_array(const fs::path& script, const std::vector<int>& indices, int max_running) {
  const ProcessResult result =
      run_process({"sbatch", "--parsable", "--array=" + slurm_array_spec(indices, max_running), script.string()});
  if (result.exit_code != 0)
    throw std::runtime_error(fmt::format("sbatch {}: {}", script.string(), first_line(result)));
  return parse_sbatch_job_id(result.out);
}

std::string SlurmQueue::submit_after(const fs::path& script, const std::string& after) {
  const ProcessResult result = run_process({"sbatch", "--parsable", "--dependency=afterany:" + after, script.string()});
  if (result.exit_code != 0)
    throw std::runtime_error(fmt::format("sbatch {}: {}", script.string(), first_line(result)));
  return parse_sbatch_job_id(result.out);
}

std::map<int, QueueStatus> SlurmQueue::query_array(const std::string& job) const {
  const ProcessResult result =
      run_process({"squeue", "--noheader", "--array", "--states=all", "--jobs=" + job, "--format=%K|%T"});
  if (result.exit_code != 0) {
    // A job Slurm has purged (MinJobAge after it ended) is no error: it is simply not known.
    if (result.err.find("Invalid job id") != std::string::npos) return {};
    throw std::runtime_error(fmt::format("squeue: {}", first_line(result)));
  }
  return parse_squeue_tasks(result.out);
}

QueueStatus SlurmQueue::query_job(const std::string& job) const {
  const std::map<int, QueueStatus> tasks = query_array(job);
  return tasks.empty() ? QueueStatus{} : tasks.begin()->second;
}

void SlurmQueue::cancel(const std::vector<std::string>& jobs) {
  if (jobs.empty()) return;
  std::vector<std::string> argv{"scancel"};
  argv.insert(argv.end(), jobs.begin(), jobs.end());
  const ProcessResult result = run_process(argv);
  if (result.exit_code != 0 && result.err.find("Invalid job id") == std::string::npos) {
    throw std::runtime_error(fmt::format("scancel: {}", first_line(result)));
  }
}

fs::path SlurmQueue::task_log(const JobRequest& request, const std::string& job, int index) const {
  return request.log_directory / log_file_name(task_log_pattern, job, index);
}

fs::path SlurmQueue::job_log(const JobRequest& request, const std::string& job) const {
  return request.log_directory / log_file_name(job_log_pattern, job, 0);
}

}  // namespace pace::farm
