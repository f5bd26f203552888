#pragma once
// The scheduler behind `pace farm`, as small as the farm needs it: write a job's script, submit an
// array (one task per chunk) and a job that runs after it, ask what became of them, cancel them.
// Slurm is the implementation (slurm_queue.h); another scheduler (PBS, LSF, HTCondor, …) is one more
// class implementing this, chosen by name in make_farm_queue() — see docs/farm.md.

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pace::farm {

// What every job asks of the scheduler.
struct JobRequest {
  std::string name;                              // job name, as the queue lists it
  std::string description;                       // what the job does, for the script's reader (lines)
  std::filesystem::path working_directory;       // where the command runs (on the shared filesystem)
  std::filesystem::path log_directory;           // where each task's output and errors go
  std::string partition;                         // empty: the scheduler's default (Slurm partition, PBS queue)
  std::string time_limit;                        // empty: the default; in the scheduler's own syntax
  std::vector<std::string> scheduler_arguments;  // passed through verbatim (sbatch options for Slurm)
};

// An array job's command: task i runs `command` with command[task_argument] replaced by
// task_values[i] (the frames of chunk i).
struct ArrayCommand {
  std::vector<std::string> command;
  std::size_t task_argument = 0;
  std::vector<std::string> task_values;
  std::string value_name = "frames";  // what the value is, for the script's reader
};

// A job's or task's state, the same for every scheduler.
enum class QueueState {
  pending,    // waiting for resources, a dependency or a hold
  running,    // running or finishing
  completed,  // exited 0
  failed,     // exited non-zero, hit its time limit, lost its node, …
  cancelled,
  unknown,  // the scheduler does not (or no longer) know it
};

const char* to_string(QueueState state) noexcept;

// A state and the scheduler's own word for it ("TIMEOUT"), for people.
struct QueueStatus {
  QueueState state = QueueState::unknown;
  std::string detail;
};

class FarmQueue {
 public:
  virtual ~FarmQueue() = default;

  // The scheduler's name as job.json records it ("slurm").
  [[nodiscard]] virtual std::string name() const = 0;
  // How its job scripts' file names end (".sbatch").
  [[nodiscard]] virtual std::string script_extension() const = 0;

  // Throws base::InputError with one line when the scheduler cannot be used from here (its
  // commands are not installed, its controller does not answer). Nothing is submitted.
  virtual void check_reachable() const = 0;

  // A script that a person could also submit by hand, for an array with one task per value of
  // `command`, at most `max_running` at once (0: no limit). Written atomically.
  virtual void write_array_script(const std::filesystem::path& script, const JobRequest& request,
                                  const ArrayCommand& command, int max_running) const = 0;
  // A script for one job running `command`.
  virtual void write_job_script(const std::filesystem::path& script, const JobRequest& request,
                                const std::vector<std::string>& command) const = 0;

  // Submits the tasks `indices` of an array script; returns the array's job id.
  virtual std::string submit_array(const std::filesystem::path& script, const std::vector<int>& indices,
                                   int max_running) = 0;
  // Submits a job script to run once job `after` has ended, however it ended; returns its id.
  virtual std::string submit_after(const std::filesystem::path& script, const std::string& after) = 0;

  // The state of each task of array job `job` that the scheduler still knows, by task index.
  [[nodiscard]] virtual std::map<int, QueueStatus> query_array(const std::string& job) const = 0;
  // The state of a single job.
  [[nodiscard]] virtual QueueStatus query_job(const std::string& job) const = 0;

  // Cancels the jobs (arrays with all their tasks); ids the scheduler no longer knows are ignored.
  virtual void cancel(const std::vector<std::string>& jobs) = 0;

  // Where a task's output goes (the scripts name it), and where a single job's does.
  [[nodiscard]] virtual std::filesystem::path task_log(const JobRequest& request, const std::string& job,
                                                       int index) const = 0;
  [[nodiscard]] virtual std::filesystem::path job_log(const JobRequest& request, const std::string& job) const = 0;
};

// The queue called `name` ("slurm"); throws base::InputError for a name pace does not know.
std::unique_ptr<FarmQueue> make_farm_queue(const std::string& name);

}  // namespace pace::farm
