// Temporary files of atomic writes: named for their process and machine, and cleaned up only when
// they are this machine's and their process is gone (farm tasks on other machines share folders).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "pace/base/atomic_file.h"
#include "scratch_directory.h"

using pace::test::ScratchDirectory;
using pace::test::write_text;
namespace fs = std::filesystem;

namespace {

// This machine's short host name, found the test's own way.
std::string host_here() {
  char buffer[256] = {};
  REQUIRE(gethostname(buffer, sizeof buffer - 1) == 0);
  const std::string host = buffer;
  return host.substr(0, host.find('.'));
}

// A process id that is not running: a child that has exited and been reaped.
long dead_pid() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  int status = 0;
  waitpid(child, &status, 0);
  return child;
}

}  // namespace

TEST_CASE("temporary names carry the process and the machine", "[atomic_file]") {
  const std::string name = pace::base::temporary_path_for("out/ball.0001.exr").filename().string();
  const std::string pid = std::to_string(getpid());
  const std::string expected_start = ".ball.0001.pace-tmp-" + pid + "-";
  CHECK(name.substr(0, expected_start.size()) == expected_start);
  const std::string host = host_here();
  const std::string expected_end = "-" + host + ".exr";
  REQUIRE(name.size() > expected_end.size());
  CHECK(name.substr(name.size() - expected_end.size()) == expected_end);
}

TEST_CASE("only this machine's temporaries of ended processes are removed", "[atomic_file]") {
  ScratchDirectory scratch;
  const std::string here = host_here();
  const std::string dead = std::to_string(dead_pid());
  const std::string alive = std::to_string(getpid());
  const std::string removed[] = {
      std::string(".b.0001.pace-tmp-") + dead + "-0-" + here + ".exr",  // this machine, process gone
      std::string(".b.0002.pace-tmp-") + dead + "-3.exr",               // no host recorded: taken as this machine's
  };
  const std::string kept[] = {
      std::string(".b.0003.pace-tmp-") + alive + "-1-" + here + ".exr",  // this machine, process running
      std::string(".b.0004.pace-tmp-") + dead + "-0-" + here + "x.exr",  // another machine whose name starts alike
      std::string(".b.0005.pace-tmp-") + dead + "-0-other-node-7.exr",   // another machine: its pids mean nothing here
      "b.0006.exr",                                                      // a frame
  };
  for (const std::string& name : removed) write_text(scratch.file(name), "x");
  for (const std::string& name : kept) write_text(scratch.file(name), "x");
  CHECK(pace::base::remove_stale_temporaries(scratch.path()) == 2);
  for (const std::string& name : removed) CHECK_FALSE(fs::exists(scratch.file(name)));
  for (const std::string& name : kept) CHECK(fs::exists(scratch.file(name)));
}
