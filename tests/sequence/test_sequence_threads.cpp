// render_sequence over threads: every frame on disk, written in the job's order, each file holding
// its own frame's picture, and the same bytes whatever the number of render threads.
#include <catch2/catch.hpp>

#include <mutex>
#include <string>
#include <vector>

#include "pace/scene/scene_evaluator.h"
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

struct Written {
  std::mutex mutex;
  std::vector<int> frames;
  std::vector<std::string> paths;
};

SequenceResult render_with_threads(const std::filesystem::path& directory, int threads, Written& written) {
  const Scene scene = sequence_test_scene();
  const SequenceJob job = sequence_test_job(directory, threads);
  SequenceHooks hooks;
  hooks.frame_written = [&](int frame, const std::string& path) {
    const std::lock_guard lock(written.mutex);
    written.frames.push_back(frame);
    written.paths.push_back(path);
  };
  return render_sequence(scene, build_prototypes(scene), job, hooks);
}

}  // namespace

TEST_CASE("a sequence writes every frame, in order, each file holding its own frame", "[sequence][threads]") {
  const ScratchDirectory out;
  Written written;
  const SequenceResult result = render_with_threads(out.path(), 2, written);
  REQUIRE_FALSE(result.error);
  CHECK_FALSE(result.cancelled);
  CHECK(result.rendered == std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8});
  CHECK(written.frames == std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8});
  // --stats' parts: evaluation is part of trace_seconds; encoding runs beside it, on the writer.
  CHECK(result.evaluate_seconds > 0);
  CHECK(result.evaluate_seconds < result.trace_seconds);
  CHECK(result.encode_seconds > 0);
  CHECK(result.wait_seconds >= 0);

  std::set<std::string> expected_names;
  for (int frame = sequence_first_frame; frame <= sequence_last_frame; ++frame) {
    INFO("frame " << frame);
    const std::string path = sequence_frame_file(out.path(), frame);
    CHECK(written.paths.at(static_cast<std::size_t>(frame - 1)) == path);
    expected_names.insert(std::filesystem::path(path).filename());
    const auto file = read_frame_file(path);
    REQUIRE(file);
    CHECK(file->width == sequence_image_size);
    CHECK(file->height == sequence_image_size);
    CHECK(file->frame == frame);
    CHECK(file->pixel(0, 0) == sequence_background);
    CHECK(file->pixel(ball_column(frame), ball_row) == sequence_ball);
    // Where the ball is in the frames before and after, this frame shows the background.
    if (frame > sequence_first_frame) CHECK(file->pixel(ball_column(frame - 1), ball_row) == sequence_background);
    if (frame < sequence_last_frame) CHECK(file->pixel(ball_column(frame + 1), ball_row) == sequence_background);
  }
  CHECK(directory_entries(out.path()) == expected_names);  // and nothing else: no temporaries
}

TEST_CASE("a sequence's files are byte-identical on 1, 2 and 4 render threads", "[sequence][threads]") {
  const ScratchDirectory one, two, four;
  Written written_one, written_two, written_four;
  REQUIRE_FALSE(render_with_threads(one.path(), 1, written_one).error);
  REQUIRE_FALSE(render_with_threads(two.path(), 2, written_two).error);
  REQUIRE_FALSE(render_with_threads(four.path(), 4, written_four).error);
  for (int frame = sequence_first_frame; frame <= sequence_last_frame; ++frame) {
    INFO("frame " << frame);
    const std::string bytes = pace::test::file_bytes(sequence_frame_file(one.path(), frame));
    REQUIRE_FALSE(bytes.empty());
    CHECK(pace::test::file_bytes(sequence_frame_file(two.path(), frame)) == bytes);
    CHECK(pace::test::file_bytes(sequence_frame_file(four.path(), frame)) == bytes);
  }
}
