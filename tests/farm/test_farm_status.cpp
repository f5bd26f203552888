// `pace farm status` without a cluster: the disk-and-queue table, and a whole job's status from
// frames written here and a queue that answers from a table (the FarmQueue interface).
#include <catch2/catch.hpp>

#include <fmt/core.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "pace/farm/farm_status.h"
#include "pace/image/image_output.h"
#include "scratch_directory.h"

using namespace pace::farm;
using pace::test::ScratchDirectory;
using pace::test::write_text;
namespace fs = std::filesystem;

namespace {

// A queue that knows what the test tells it: task states per array job, and one assemble state.
class TableQueue final : public FarmQueue {
 public:
  std::map<std::string, std::map<int, QueueStatus>> arrays;
  QueueStatus assemble;

  std::string name() const override { return "table"; }
  std::string script_extension() const override { return ".sh"; }
  void check_reachable() const override {}
  void write_array_script(const fs::path&, const JobRequest&, const ArrayCommand&, int) const override {}
  void write_job_script(const fs::path&, const JobRequest&, const std::vector<std::string>&) const override {}
  std::string submit_array(const fs::path&, const std::vector<int>&, int) override { return "0"; }
  std::string submit_after(const fs::path&, const std::string&) override { return "0"; }
  std::map<int, QueueStatus> query_array(const std::string& job) const override {
    const auto found = arrays.find(job);
    return found == arrays.end() ? std::map<int, QueueStatus>{} : found->second;
  }
  QueueStatus query_job(const std::string&) const override { return assemble; }
  void cancel(const std::vector<std::string>&) override {}
  fs::path task_log(const JobRequest& request, const std::string& job, int index) const override {
    return request.log_directory / (job + "-" + std::to_string(index) + ".log");
  }
  fs::path job_log(const JobRequest& request, const std::string& job) const override {
    return request.log_directory / (job + ".log");
  }
};

void write_frame(const std::string& path, int frame) {
  pace::image::write_image(pace::image::make_image(4, 2), path, {24, frame, "test"});
}

}  // namespace

TEST_CASE("a chunk's state puts the disk and the queue together", "[farm]") {
  struct Row {
    bool complete;
    QueueState task;
    ChunkState expected;
  };
  const Row table[] = {
      {true, QueueState::completed, ChunkState::done},       {true, QueueState::unknown, ChunkState::done},
      {true, QueueState::failed, ChunkState::done},      // a later run or a person made the frames
      {true, QueueState::running, ChunkState::running},  // still writing: not done yet
      {true, QueueState::pending, ChunkState::pending},      {false, QueueState::pending, ChunkState::pending},
      {false, QueueState::running, ChunkState::running},     {false, QueueState::failed, ChunkState::failed},
      {false, QueueState::cancelled, ChunkState::cancelled}, {false, QueueState::completed, ChunkState::missing},
      {false, QueueState::unknown, ChunkState::missing},
  };
  for (const Row& row : table) {
    INFO(row.complete << " " << to_string(row.task));
    CHECK(chunk_state(row.complete, row.task) == row.expected);
  }
}

TEST_CASE("status reads frames from the disk and states from the queue", "[farm]") {
  ScratchDirectory scratch;
  FarmJob job;
  job.directory = scratch.path() / "job";
  job.output = (scratch.path() / "f.####.png").string();
  job.chunk_size = 2;
  job.chunks = split_into_chunks({1, 2, 3, 4, 5, 6, 7}, 2);  // 1-2, 3-4, 5-6, 7
  job.submissions = {{"10", "11", {0, 1, 2, 3}, ""}, {"20", "21", {2}, ""}};
  for (const int frame : {1, 2, 3, 5, 6}) write_frame(scratch.file(fmt::format("f.{:04d}.png", frame)), frame);
  // Frame 4 is missing; frame 7 is cut short, as by a full disk under a non-atomic writer.
  write_text(scratch.file("f.0007.png"), "\x89PNG\r\n\x1a\n truncated");
  fs::create_directories(job.log_directory());
  write_text((job.log_directory() / "10-1.log").string(), "frame 3 (1/2)\nerror: out of luck\n");

  TableQueue queue;
  queue.arrays["10"] = {{0, {QueueState::completed, "COMPLETED"}},
                        {1, {QueueState::failed, "FAILED"}},
                        {2, {QueueState::failed, "FAILED"}},  // superseded by array 20
                        {3, {QueueState::running, "RUNNING"}}};
  queue.arrays["20"] = {{2, {QueueState::completed, "COMPLETED"}}};
  queue.assemble = {QueueState::pending, "PENDING"};

  const FarmStatus status = farm_status(job, queue);
  CHECK(status.frames_total == 7);
  CHECK(status.frames_done == 5);
  CHECK(status.missing == std::vector<int>{4, 7});
  CHECK_FALSE(status.complete());
  REQUIRE(status.chunks.size() == 4);
  CHECK(status.chunks[0].state == ChunkState::done);
  CHECK(status.chunks[1].state == ChunkState::failed);
  CHECK(status.chunks[1].missing == std::vector<int>{4});
  CHECK(status.chunks[2].state == ChunkState::done);
  CHECK(status.chunks[3].state == ChunkState::running);
  CHECK(status.chunks[3].frames == "7");
  CHECK(status.assemble.state == QueueState::pending);

  CHECK(status_json(status).dump() ==
        R"({"frames_total":7,"frames_done":5,"missing":[4,7],"chunks":[{"index":0,"frames":"1-2","state":"done"},)"
        R"({"index":1,"frames":"3-4","state":"failed"},{"index":2,"frames":"5-6","state":"done"},)"
        R"({"index":3,"frames":"7","state":"running"}]})");
  const std::string text = status_text(job, status);
  CHECK_THAT(text, Catch::Contains("5 of 7 frames done; missing 4,7"));
  CHECK_THAT(text, Catch::Contains("chunk 1 (frames 3-4): failed (FAILED), missing 4"));
  CHECK_THAT(text, Catch::Contains("  | error: out of luck\n"));
  CHECK_THAT(text, Catch::Contains("chunk 3 (frames 7): running"));
  CHECK_THAT(text, !Catch::Contains("chunk 0 "));
}

TEST_CASE("a log's tail is its last lines", "[farm]") {
  ScratchDirectory scratch;
  write_text(scratch.file("log"), "1\n2\n3\n4\n5\n");
  CHECK(tail_of_file(scratch.file("log"), 2) == "4\n5\n");
  CHECK(tail_of_file(scratch.file("log"), 10) == "1\n2\n3\n4\n5\n");
  CHECK(tail_of_file(scratch.file("none"), 3).empty());
}
