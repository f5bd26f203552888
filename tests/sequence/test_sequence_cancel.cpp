// render_sequence cancelled: it stops, says so, and leaves only complete frames — those it had
// rendered — with no temporary files.
#include <catch2/catch.hpp>

#include <atomic>
#include <string>
#include <vector>

#include "pace/scene/scene_evaluator.h"
#include "pace/sequence/frame_writer.h"
#include "pace/sequence/sequence_render.h"
#include "scratch_directory.h"
#include "sequence_test_scene.h"

using namespace pace::image;
using namespace pace::world;
using namespace pace::trace;
using namespace pace::scene;
using namespace pace::sequence;
using namespace pace::test;
using pace::test::ScratchDirectory;

namespace {

// Every file in `directory` is a complete frame of `frames`, and every frame of `frames` is there.
void check_only_complete_frames(const std::filesystem::path& directory, const std::vector<int>& frames) {
  std::set<std::string> expected_names;
  for (const int frame : frames) {
    INFO("frame " << frame);
    const std::string path = sequence_frame_file(directory, frame);
    expected_names.insert(std::filesystem::path(path).filename());
    const auto file = read_frame_file(path);
    REQUIRE(file);
    CHECK(file->frame == frame);
    CHECK(file->pixel(ball_column(frame), ball_row) == sequence_ball);
  }
  CHECK(directory_entries(directory) == expected_names);
}

}  // namespace

TEST_CASE("a sequence cancelled before its fourth frame leaves frames 1-3, complete, and nothing else",
          "[sequence][cancel]") {
  const ScratchDirectory out;
  const Scene scene = sequence_test_scene();
  int asked = 0;
  SequenceHooks hooks;
  hooks.cancel_requested = [&] { return ++asked == 4; };  // asked before each frame
  const SequenceResult result = render_sequence(scene, build_prototypes(scene), sequence_test_job(out.path()), hooks);
  CHECK(result.cancelled);
  CHECK_FALSE(result.error);
  CHECK(asked == 4);
  CHECK(result.rendered == std::vector<int>{1, 2, 3});
  check_only_complete_frames(out.path(), {1, 2, 3});
}

TEST_CASE("a sequence cancelled from the writer thread stops early and leaves only complete frames",
          "[sequence][cancel]") {
  // Cancelled as the first frame reaches the disk. By then the render loop can have queued at most
  // FrameWriter::capacity more frames and be waiting to queue one beyond them, so at most
  // 2 + capacity frames are rendered of the 8.
  const ScratchDirectory out;
  const Scene scene = sequence_test_scene();
  std::atomic<bool> cancel{false};
  SequenceHooks hooks;
  hooks.frame_written = [&](int, const std::string&) { cancel = true; };
  hooks.cancel_requested = [&] { return cancel.load(); };
  const SequenceResult result = render_sequence(scene, build_prototypes(scene), sequence_test_job(out.path()), hooks);
  CHECK(result.cancelled);
  CHECK_FALSE(result.error);
  REQUIRE_FALSE(result.rendered.empty());
  CHECK(result.rendered.size() <= 2 + FrameWriter::capacity);
  // The frames rendered are the sequence's first ones, and exactly those are on disk, whole.
  std::vector<int> first_frames;
  for (int frame = 1; frame <= static_cast<int>(result.rendered.size()); ++frame) first_frames.push_back(frame);
  CHECK(result.rendered == first_frames);
  check_only_complete_frames(out.path(), result.rendered);
}
