// The command line's exit codes: what escapes a subcommand is the user's mistake only when it is a
// base::InputError; anything else — a fault of pace's own, such as the renderer refusing its
// input with std::invalid_argument — is a failure (1), never bad input (2).
#include <catch2/catch.hpp>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "pace/base/input_error.h"
#include "pace/cli/app.h"
#include "pace/cli/command.h"
#include "pace/scene/scene_error.h"
#include "scratch_directory.h"

using namespace pace::cli;
using pace::test::ScratchDirectory;

TEST_CASE("run_action: InputError is bad input, every other exception a failure", "[command_line]") {
  const auto throwing = [](auto error) { return CommandAction([error]() -> int { throw error; }); };
  CHECK(run_action("render", [] { return 0; }) == exit_ok);
  CHECK(run_action("speed", [] { return exit_failure; }) == exit_failure);
  CHECK(run_action("render", throwing(pace::base::InputError("--width 0"))) == exit_bad_input);
  CHECK(run_action("render", throwing(pace::scene::SceneError("a.json", "/fps", {}, "expected a number"))) ==
        exit_bad_input);
  CHECK(run_action("compare", throwing(pace::base::InputError("--frames"))) == exit_compare_bad_input);
  // The renderer's and anim's preconditions throw std::invalid_argument: a fault of pace's own.
  CHECK(run_action("render", throwing(std::invalid_argument("render settings: samples 0"))) == exit_failure);
  CHECK(run_action("speed", throwing(std::invalid_argument("camera: look_at equals position"))) == exit_failure);
  CHECK(run_action("render", throwing(std::runtime_error("No space left on device"))) == exit_failure);
}

TEST_CASE("usage errors are bad input, --help and --version succeed", "[command_line]") {
  CHECK(run_command_line({"--version"}) == exit_ok);
  CHECK(run_command_line({"render", "--help"}) == exit_ok);
  CHECK(run_command_line({"render", "--no-such-option"}) == exit_bad_input);
  CHECK(run_command_line({"render", "--width", "wide"}) == exit_bad_input);
  CHECK(run_command_line({"no-such-command"}) == exit_bad_input);
  CHECK(run_command_line({"speed", "--plot-width", "10"}) == exit_bad_input);
  CHECK(run_command_line({"compare", "only-one.png"}) == exit_compare_bad_input);
}

TEST_CASE("a renderer std::invalid_argument reached through a real command exits 1, not 2", "[command_line]") {
  // A valid scene of one frame whose camera reaches its look_at point at frame 2, outside the
  // scene's range (the loader checks the camera over the range only). Measuring or rendering
  // frame 2 makes the renderer's Camera throw std::invalid_argument: pace's failure, not bad input.
  ScratchDirectory scratch;
  const std::string scene = scratch.file("camera_lands.json");
  pace::test::write_text(scene, R"({"frames": {"start": 1, "end": 1}, "image": {"width": 32, "height": 32},
    "camera": {"projection": "orthographic", "up": [0, 0, -1], "height": 4, "look_at": [0, 0, 0],
               "position": {"knots": [[1, [0, 10, 0]], [2, [0, 0, 0]]], "interpolation": "linear"}},
    "objects": [{"name": "ball", "shape": "sphere",
                 "position": {"path": {"type": "catmull-rom", "points": [[-1, 0, 0], [1, 0, 0]]}}}]})");
  CHECK(run_command_line({"speed", scene, "--frames", "1", "--csv"}) == exit_ok);
  CHECK(run_command_line({"speed", scene, "--frames", "1-2", "--csv"}) == exit_failure);
  const std::string frames = scratch.file("out/f.####.png");
  CHECK(run_command_line({"render", scene, "--frames", "2", "-o", frames, "--quiet"}) == exit_failure);
  CHECK_FALSE(std::filesystem::exists(scratch.file("out/f.0002.png")));
}
