// render_sequence with skip_existing: frames complete on disk are kept as they are, missing and
// truncated ones are rendered again; a failing write is a result, not an exception.
#include <catch2/catch.hpp>

#include <fstream>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>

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

SequenceResult render_test_sequence(const SequenceJob& job) {
  const Scene scene = sequence_test_scene();
  return render_sequence(scene, build_prototypes(scene), job);
}

// A complete 64 x 64 RGBA EXR of one grey, written by OpenImageIO itself: no render makes it.
void write_grey_exr(const std::string& path, float grey) {
  const std::vector<float> pixels(4 * sequence_image_size * sequence_image_size, grey);
  auto output = OIIO::ImageOutput::create(path);
  REQUIRE(output);
  const OIIO::ImageSpec spec(sequence_image_size, sequence_image_size, 4, OIIO::TypeDesc::FLOAT);
  REQUIRE(output->open(path, spec));
  REQUIRE(output->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
  REQUIRE(output->close());
}

}  // namespace

TEST_CASE("skip_existing keeps complete frames and renders the missing and truncated ones", "[sequence][skip]") {
  const ScratchDirectory out;
  SequenceJob job = sequence_test_job(out.path());
  REQUIRE_FALSE(render_test_sequence(job).error);

  // Frame 3 truncated to half its bytes, frame 5 removed, frame 6 replaced by a grey image that
  // no render of this scene gives; the other five stay as rendered.
  const std::string truncated = sequence_frame_file(out.path(), 3);
  const std::string bytes = pace::test::file_bytes(truncated);
  std::ofstream(truncated, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  std::filesystem::remove(sequence_frame_file(out.path(), 5));
  write_grey_exr(sequence_frame_file(out.path(), 6), 0.375f);
  std::vector<std::string> before;
  for (int frame = sequence_first_frame; frame <= sequence_last_frame; ++frame)
    before.push_back(pace::test::file_bytes(sequence_frame_file(out.path(), frame)));

  job.skip_existing = true;
  const SequenceResult result = render_test_sequence(job);
  REQUIRE_FALSE(result.error);
  CHECK(result.rendered == std::vector<int>{3, 5});
  CHECK(result.kept == 6);
  for (const int frame : {1, 2, 4, 6, 7, 8}) {
    INFO("kept frame " << frame);
    CHECK(pace::test::file_bytes(sequence_frame_file(out.path(), frame)) ==
          before.at(static_cast<std::size_t>(frame - 1)));
  }
  const auto grey = read_frame_file(sequence_frame_file(out.path(), 6));
  REQUIRE(grey);
  CHECK(grey->pixel(ball_column(6), ball_row) == glm::vec4(0.375f));
  for (const int frame : {3, 5}) {
    INFO("rendered again: frame " << frame);
    const auto file = read_frame_file(sequence_frame_file(out.path(), frame));
    REQUIRE(file);
    CHECK(file->frame == frame);
    CHECK(file->pixel(ball_column(frame), ball_row) == sequence_ball);
    CHECK(file->pixel(0, 0) == sequence_background);
  }
  CHECK(directory_entries(out.path()).size() == 8);
}

TEST_CASE("skip_existing over a complete sequence renders nothing", "[sequence][skip]") {
  const ScratchDirectory out;
  SequenceJob job = sequence_test_job(out.path());
  REQUIRE_FALSE(render_test_sequence(job).error);
  job.skip_existing = true;
  int started_with = -1;
  SequenceHooks hooks;
  hooks.started = [&](int frame_count) { started_with = frame_count; };
  const Scene scene = sequence_test_scene();
  const SequenceResult result = render_sequence(scene, build_prototypes(scene), job, hooks);
  REQUIRE_FALSE(result.error);
  CHECK(result.rendered.empty());
  CHECK(result.kept == 8);
  CHECK(started_with == 0);
}

TEST_CASE("a sequence whose frames cannot be written returns the error and writes nothing", "[sequence][writer]") {
  const ScratchDirectory out;
  pace::test::write_text(out.file("not_a_directory"), "");
  SequenceJob job = sequence_test_job(out.path() / "not_a_directory");
  SequenceResult result;
  REQUIRE_NOTHROW(result = render_test_sequence(job));
  REQUIRE(result.error);
  INFO(*result.error);
  CHECK(result.error->find("not_a_directory") != std::string::npos);
  CHECK(directory_entries(out.path()) == std::set<std::string>{"not_a_directory"});
}
