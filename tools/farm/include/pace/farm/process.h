#pragma once
// Running another program and reading what it printed: how `pace farm` talks to a scheduler's
// commands (sbatch, squeue, scancel).

#include <string>
#include <vector>

namespace pace::farm {

struct ProcessResult {
  int exit_code = 0;  // the program's exit status; 128 + N when killed by signal N
  std::string out;    // everything it wrote to stdout
  std::string err;    // everything it wrote to stderr
};

// Runs `argv[0]` (looked up on PATH) with the rest of `argv` as its arguments, stdin from /dev/null,
// and waits for it. Throws std::runtime_error naming the program if it cannot be started.
ProcessResult run_process(const std::vector<std::string>& argv);

// True if `program` names an executable file on PATH.
bool on_path(const std::string& program);

}  // namespace pace::farm
