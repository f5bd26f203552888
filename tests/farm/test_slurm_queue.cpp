// The Slurm queue's text in and out, without a cluster: sbatch --parsable ids, squeue's states,
// --array specs, shell quoting, and the scripts read back by bash itself.
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "pace/farm/slurm_queue.h"
#include "scratch_directory.h"

using namespace pace::farm;
using pace::test::file_bytes;
using pace::test::ScratchDirectory;

namespace {

// What a shell command prints (the test's own runner, independent of pace's run_process).
std::string shell_output(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  REQUIRE(pipe);
  std::string out;
  std::array<char, 256> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  return out;
}

JobRequest request_in(const ScratchDirectory& scratch) {
  JobRequest request;
  request.name = "pace-ball top";
  request.description = "a test job\nsecond line";
  request.working_directory = scratch.path();
  request.log_directory = scratch.path() / "logs";
  return request;
}

}  // namespace

TEST_CASE("sbatch --parsable output gives the job id", "[farm]") {
  CHECK(parse_sbatch_job_id("1234\n") == "1234");
  CHECK(parse_sbatch_job_id("98;cluster-a\n") == "98");
  CHECK_THROWS_AS(parse_sbatch_job_id(""), std::runtime_error);
  CHECK_THROWS_AS(parse_sbatch_job_id("sbatch: error: Batch job submission failed"), std::runtime_error);
}

TEST_CASE("Slurm job states map to farm states", "[farm]") {
  struct Row {
    const char* word;
    QueueState state;
  };
  const Row table[] = {
      {"PENDING", QueueState::pending},     {"RUNNING", QueueState::running},
      {"COMPLETING", QueueState::running},  {"COMPLETED", QueueState::completed},
      {"FAILED", QueueState::failed},       {"TIMEOUT", QueueState::failed},
      {"NODE_FAIL", QueueState::failed},    {"OUT_OF_MEMORY", QueueState::failed},
      {"CANCELLED", QueueState::cancelled}, {"CANCELLED by 0", QueueState::cancelled},
      {"SUSPENDED", QueueState::pending},   {"SOMETHING_NEW", QueueState::unknown},
  };
  for (const Row& row : table) {
    INFO(row.word);
    CHECK(slurm_state(row.word).state == row.state);
  }
  CHECK(slurm_state("CANCELLED by 0").detail == "CANCELLED");
}

TEST_CASE("squeue's task lines are read by task index", "[farm]") {
  const auto tasks = parse_squeue_tasks("4|COMPLETED\n3|RUNNING\n0|FAILED\n12|PENDING\nnoise\n");
  REQUIRE(tasks.size() == 4);
  CHECK(tasks.at(0).state == QueueState::failed);
  CHECK(tasks.at(3).state == QueueState::running);
  CHECK(tasks.at(4).state == QueueState::completed);
  CHECK(tasks.at(12).state == QueueState::pending);
  const auto single = parse_squeue_tasks("N/A|PENDING\n");  // a job that is not an array
  REQUIRE(single.size() == 1);
  CHECK(single.at(0).state == QueueState::pending);
  CHECK(parse_squeue_tasks("").empty());
}

TEST_CASE("array specs use Slurm's syntax", "[farm]") {
  CHECK(slurm_array_spec({0, 1, 2, 3, 4, 5, 6}, 0) == "0-6");
  CHECK(slurm_array_spec({0, 1, 2, 3, 4, 5, 6}, 2) == "0-6%2");
  CHECK(slurm_array_spec({1, 5}, 0) == "1,5");
  CHECK(slurm_array_spec({0, 2, 4, 6, 9}, 3) == "0-6:2,9%3");
  CHECK(slurm_array_spec({7}, 0) == "7");
}

TEST_CASE("shell quoting survives bash", "[farm]") {
  CHECK(shell_quote("plain/path-1.png") == "plain/path-1.png");
  CHECK(shell_quote("out/b.####.png") == "'out/b.####.png'");
  const std::vector<std::string> awkward = {"a b", "it's", "$HOME", "#", "", "x\"y", "`date`", "*"};
  for (const std::string& argument : awkward) {
    INFO(argument);
    CHECK(shell_output("printf '%s' " + shell_quote(argument)) == argument);
  }
}

TEST_CASE("an array script runs task i with chunk i's value, as bash reads it", "[farm]") {
  ScratchDirectory scratch;
  const SlurmQueue queue;
  ArrayCommand command;
  command.command = {"printf", "[%s]", "render", "CHUNK", "out/b.####.png", "it's"};
  command.task_argument = 3;
  command.task_values = {"1-3", "4-6", "7"};
  const auto script = scratch.path() / "render.sbatch";
  queue.write_array_script(script, request_in(scratch), command, 2);
  const std::string text = file_bytes(script.string());
  CHECK(text.rfind("#!/bin/bash\n# a test job\n# second line\n", 0) == 0);
  CHECK(text.find("#SBATCH --array=0-2%2\n") != std::string::npos);
  CHECK(text.find("#SBATCH --job-name=pace-ball_top\n") != std::string::npos);
  CHECK(text.find("#SBATCH --output=" + (scratch.path() / "logs").string() + "/chunk-%a-job%A.log\n") !=
        std::string::npos);
  const std::string run = "SLURM_ARRAY_TASK_ID=";
  CHECK(shell_output(run + "0 bash " + script.string()) == "[render][1-3][out/b.####.png][it's]");
  CHECK(shell_output(run + "2 bash " + script.string()) == "[render][7][out/b.####.png][it's]");
  CHECK(shell_output(run + "3 bash " + script.string() + " 2>&1; echo \" exit $?\"") ==
        "no task 3 in this array (0-2)\n exit 2\n");
  CHECK(queue.task_log(request_in(scratch), "41", 5) == scratch.path() / "logs" / "chunk-5-job41.log");
}

TEST_CASE("a job script carries partition, time and extra sbatch options", "[farm]") {
  ScratchDirectory scratch;
  const SlurmQueue queue;
  JobRequest request = request_in(scratch);
  request.partition = "render";
  request.time_limit = "30:00";
  request.scheduler_arguments = {"--account=anim", "--hold"};
  request.log_directory = scratch.path() / "100%" / "logs";  // a literal % in a folder name
  const auto script = scratch.path() / "assemble.sbatch";
  queue.write_job_script(script, request, {"echo", "checked"});
  const std::string text = file_bytes(script.string());
  for (const std::string line : {"#SBATCH --partition=render\n", "#SBATCH --time=30:00\n", "#SBATCH --account=anim\n",
                                 "#SBATCH --hold\n", "exec echo checked\n"}) {
    INFO(line);
    CHECK(text.find(line) != std::string::npos);
  }
  CHECK(text.find("100%%/logs/assemble-job%j.log") != std::string::npos);
  CHECK(shell_output("bash " + script.string()) == "checked\n");
  CHECK(queue.job_log(request, "7") == scratch.path() / "100%" / "logs" / "assemble-job7.log");
}
