// job.json: what submit writes, status, resubmit, cancel and check read back; a damaged file is
// named with the key at fault.
#include <catch2/catch.hpp>

#include <cctype>
#include <filesystem>
#include <string>

#include "pace/base/input_error.h"
#include "pace/farm/farm_job.h"
#include "scratch_directory.h"

using namespace pace::farm;
using pace::base::InputError;
using pace::test::file_bytes;
using pace::test::ScratchDirectory;
using pace::test::write_text;
namespace fs = std::filesystem;

namespace {

FarmJob sample_job(const fs::path& directory) {
  FarmJob job;
  job.directory = directory;
  job.scene = "scenes/ball.json";
  job.output = "/shared/out/ball.####.exr";
  job.chunk_size = 3;
  job.chunks = split_into_chunks({1, 2, 3, 4, 5, 6, 7, 9}, 3);
  job.task.command = {"/opt/pace/bin/pace", "render", "scenes/ball.json", "--frames", "CHUNK", "--skip-existing"};
  job.task.task_argument = 4;
  job.task.task_values = {"1-3", "4-6", "7,9"};
  job.assemble = {"/opt/pace/bin/pace", "farm", "check", directory.string()};
  job.request.name = "pace-ball";
  job.request.working_directory = "/shared";
  job.request.partition = "render";
  job.request.scheduler_arguments = {"--account=anim"};
  job.max_running = 4;
  job.array_script = "render.sbatch";
  job.assemble_script = "assemble.sbatch";
  job.gif = "/shared/out/ball.gif";
  job.gif_fps = 30;
  job.submissions = {{"100", "101", {0, 1, 2}, "2025-03-01T14:02:11"}, {"200", "201", {1}, "2025-03-01T15:00:00"}};
  return job;
}

}  // namespace

TEST_CASE("job.json reads back what was written", "[farm]") {
  ScratchDirectory scratch;
  const FarmJob job = sample_job(scratch.path());
  write_farm_job(job);
  const std::string text = file_bytes(scratch.file("job.json"));
  CHECK_THAT(text, Catch::Contains(R"("frames": "1-7,9")"));
  CHECK_THAT(text, Catch::Contains(R"("array_job": "200")"));  // the latest, for a person reading it
  const FarmJob read = read_farm_job(scratch.path());
  CHECK(read.scene == job.scene);
  CHECK(read.output == job.output);
  REQUIRE(read.chunks.size() == 3);
  CHECK(read.chunks[2].frames == std::vector<int>{7, 9});
  CHECK(read.task.command == job.task.command);
  CHECK(read.task.task_argument == 4);
  CHECK(read.task.task_values == job.task.task_values);
  CHECK(read.request.partition == "render");
  CHECK(read.request.scheduler_arguments == job.request.scheduler_arguments);
  CHECK(read.max_running == 4);
  CHECK(read.gif_fps == 30);
  REQUIRE(read.submissions.size() == 2);
  CHECK(read.submissions[0].chunks == std::vector<int>{0, 1, 2});
  CHECK(read.latest_submission_of(1)->array_job == "200");
  CHECK(read.latest_submission_of(2)->array_job == "100");
  CHECK(read.frames() == std::vector<int>{1, 2, 3, 4, 5, 6, 7, 9});
}

TEST_CASE("a damaged job.json is named with the key at fault", "[farm]") {
  ScratchDirectory scratch;
  CHECK_THROWS_WITH(read_farm_job(scratch.path()),
                    Catch::Contains("is " + scratch.path().string() + " a pace farm job folder"));
  write_text(scratch.file("job.json"), "{ not json");
  CHECK_THROWS_AS(read_farm_job(scratch.path()), InputError);
  CHECK_THROWS_WITH(read_farm_job(scratch.path()), Catch::Contains("not JSON"));

  write_farm_job(sample_job(scratch.path()));
  const std::string good = file_bytes(scratch.file("job.json"));
  struct Row {
    std::string from, to, named;
  };
  const Row table[] = {
      {R"("chunk_size": 3)", R"("chunk_size": "3")", "/chunk_size: unexpected string"},
      {R"("frames": "7,9")", R"("frames": "9-7")", "/chunks/2/frames: frame list"},
      {R"("index": 1,)", R"("index": 5,)", "/chunks/1/index: expected 1"},
      {R"("task_argument": 4)", R"("task_argument": 40)", "/task_argument: past the end"},
      {R"("scene": "scenes/ball.json",)", "", "/scene: missing"},
      {R"("pace_farm_job": 1)", R"("pace_farm_job": 2)", "/pace_farm_job: expected version 1"},
  };
  for (const Row& row : table) {
    INFO(row.named);
    const auto at = good.find(row.from);
    REQUIRE(at != std::string::npos);
    write_text(scratch.file("job.json"), std::string(good).replace(at, row.from.size(), row.to));
    CHECK_THROWS_AS(read_farm_job(scratch.path()), InputError);
    CHECK_THROWS_WITH(read_farm_job(scratch.path()), Catch::Contains("job.json: " + row.named));
  }
}

TEST_CASE("the default job folder is <output folder>/.pace-farm/<scene>-<time>", "[farm]") {
  ScratchDirectory scratch;
  const fs::path first = default_job_directory(scratch.file("out/ball.####.png"), "scenes/ball_top.json");
  CHECK(first.parent_path() == scratch.path() / "out" / ".pace-farm");
  // ball_top-YYYYmmdd-HHMMSS
  const std::string name = first.filename().string();
  REQUIRE(name.size() == std::string("ball_top-20250301-140211").size());
  CHECK(name.substr(0, 11) == "ball_top-20");
  CHECK(name[17] == '-');
  for (const std::size_t digit : {11, 12, 13, 14, 15, 16, 18, 19, 20, 21, 22, 23}) {
    CHECK(std::isdigit(static_cast<unsigned char>(name[digit])));
  }
  // Two jobs in the same second get folders of their own (tried again if the clock ticked between).
  for (int attempt = 0; attempt < 5; ++attempt) {
    const fs::path taken = default_job_directory(scratch.file("out/ball.####.png"), "scenes/ball_top.json");
    fs::create_directories(taken);
    const fs::path next = default_job_directory(scratch.file("out/ball.####.png"), "scenes/ball_top.json");
    if (next.string().substr(0, taken.string().size()) != taken.string()) continue;
    CHECK(next.string() == taken.string() + "-2");
    return;
  }
  FAIL("the clock ticked between every pair of calls");
}
