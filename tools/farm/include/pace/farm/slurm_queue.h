#pragma once
// The farm queue on Slurm: sbatch scripts with #SBATCH lines, submitted with `sbatch --parsable`,
// followed with `squeue --states=all` (no accounting database needed), cancelled with scancel.
// Slurm keeps finished jobs for MinJobAge (300 s by default); after that a task's state is unknown
// and the frames on disk tell what became of it.

#include <map>
#include <string>
#include <vector>

#include "pace/farm/farm_queue.h"

namespace pace::farm {

class SlurmQueue final : public FarmQueue {
 public:
  [[nodiscard]] std::string name() const override { return "slurm"; }
  [[nodiscard]] std::string script_extension() const override { return ".sbatch"; }
  void check_reachable() const override;
  void write_array_script(const std::filesystem::path& script, const JobRequest& request, const ArrayCommand& command,
                          int max_running) const override;
  void write_job_script(const std::filesystem::path& script, const JobRequest& request,
                        const std::vector<std::string>& command) const override;
  std::string submit_array(const std::filesystem::path& script, const std::vector<int>& indices,
                           int max_running) override;
  std::string submit_after(const std::filesystem::path& script, const std::string& after) override;
  [[nodiscard]] std::map<int, QueueStatus> query_array(const std::string& job) const override;
  [[nodiscard]] QueueStatus query_job(const std::string& job) const override;
  void cancel(const std::vector<std::string>& jobs) override;
  [[nodiscard]] std::filesystem::path task_log(const JobRequest& request, const std::string& job,
                                               int index) const override;
  [[nodiscard]] std::filesystem::path job_log(const JobRequest& request, const std::string& job) const override;
};

// The pieces of SlurmQueue that are plain text in, text out (tested without a cluster).

// The job id from `sbatch --parsable` output: "1234" or "1234;cluster". Throws std::runtime_error
// when there is none.
std::string parse_sbatch_job_id(const std::string& output);

// A Slurm job state word (PENDING, RUNNING, COMPLETED, TIMEOUT, …) as a farm state.
QueueStatus slurm_state(const std::string& word);

// `squeue -h -r --states=all -o %K|%T` output: one "task index|STATE" line per task ("N/A" as the
// index of a job that is not an array).
std::map<int, QueueStatus> parse_squeue_tasks(const std::string& output);

// sbatch's --array value: "0-6", "1,4,9-12", "0-20:2", with "%M" when at most M run at once.
std::string slurm_array_spec(const std::vector<int>& indices, int max_running);

// An argument as the shell reads it back: bare when it is only safe characters, else single-quoted.
std::string shell_quote(const std::string& argument);

}  // namespace pace::farm
