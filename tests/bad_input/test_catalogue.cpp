// The bad-input catalogue (catalogue.txt), in process: every malformed or hostile input given to
// `pace render` (or the command a case names: `pace retime`) through run_command_line() — the code the `pace` binary
// runs — must exit 2 with exactly one line on stderr containing the expected text (and, for a scene case, the scene's
// name), and write no file. One process for all cases; tests/cli/render_cli_test.sh runs one case
// through the real binary.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "pace/cli/app.h"
#include "pace/cli/command.h"
#include "scratch_directory.h"

namespace fs = std::filesystem;
using pace::test::ScratchDirectory;

namespace {

const fs::path catalogue_dir = PACE_SOURCE_DIR "/tests/bad_input";

struct Case {
  int line = 0;                      // in catalogue.txt
  std::string command = "render";    // the subcommand: "render", or the first word of the first column
  std::vector<std::string> leading;  // options before the file ("--from-frames" of `speed --from-frames PATTERN`)
  std::string scene;                 // in scenes/ (or a frame pattern there)
  std::vector<std::string> extra;    // arguments after the scene; "{tmp}" is the case's output directory
  std::string expected;              // text the one-line error must contain
};

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

std::vector<Case> read_catalogue() {
  std::ifstream in(catalogue_dir / "catalogue.txt");
  REQUIRE(in);
  std::vector<Case> cases;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (trimmed(line).empty() || trimmed(line).front() == '#') continue;
    const auto bar = line.find('|'), second = line.find('|', bar + 1);
    INFO("catalogue.txt:" << number << ": " << line);
    REQUIRE(second != std::string::npos);
    Case entry{number, "render", {}, trimmed(line.substr(0, bar)), {}, trimmed(line.substr(second + 1))};
    // "COMMAND [OPTION ...] FILE": the words between the command and the file go before the file.
    if (const auto space = entry.scene.find(' '); space != std::string::npos) {
      entry.command = entry.scene.substr(0, space);
      entry.scene = trimmed(entry.scene.substr(space + 1));
    }
    if (const auto space = entry.scene.rfind(' '); space != std::string::npos) {
      std::istringstream leading(entry.scene.substr(0, space));
      for (std::string word; leading >> word;) entry.leading.push_back(word);
      entry.scene = trimmed(entry.scene.substr(space + 1));
    }
    std::istringstream words(line.substr(bar + 1, second - bar - 1));
    for (std::string word; words >> word;) entry.extra.push_back(word);
    REQUIRE(!entry.expected.empty());
    cases.push_back(std::move(entry));
  }
  return cases;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// Runs the command line with stdout and stderr sent to files; returns the exit code.
int run_captured(const std::vector<std::string>& arguments, const std::string& out, const std::string& err) {
  std::fflush(stdout);
  std::fflush(stderr);
  const int saved_out = ::dup(1), saved_err = ::dup(2);
  std::FILE* out_file = std::fopen(out.c_str(), "w");
  std::FILE* err_file = std::fopen(err.c_str(), "w");
  REQUIRE((out_file && err_file && saved_out >= 0 && saved_err >= 0));
  ::dup2(::fileno(out_file), 1);
  ::dup2(::fileno(err_file), 2);
  const int code = pace::cli::run_command_line(arguments);
  std::fflush(stdout);
  std::fflush(stderr);
  ::dup2(saved_out, 1);
  ::dup2(saved_err, 2);
  ::close(saved_out);
  ::close(saved_err);
  std::fclose(out_file);
  std::fclose(err_file);
  return code;
}

// The working directory for the duration of a scope.
class WorkingDirectory {
 public:
  explicit WorkingDirectory(const fs::path& path) : previous_(fs::current_path()) { fs::current_path(path); }
  ~WorkingDirectory() { fs::current_path(previous_); }
  WorkingDirectory(const WorkingDirectory&) = delete;
  WorkingDirectory& operator=(const WorkingDirectory&) = delete;

 private:
  fs::path previous_;
};

// Checks one case of `pace COMMAND [LEADING...] SCENE EXTRA...`; `scene` is a path relative to scenes/ (or
// absolute). A command other than render writes only where its arguments say (-o {tmp}/...).
void check_case(const std::string& command, const std::vector<std::string>& leading, const std::string& scene,
                std::vector<std::string> extra, const std::string& expected, const std::string& where) {
  ScratchDirectory scratch;
  const fs::path output = scratch.path() / "out";
  fs::create_directory(output);
  bool has_output = false;
  for (std::string& argument : extra) {
    argument = replaced(argument, "{tmp}", output.string());
    has_output = has_output || argument == "-o";
  }
  std::vector<std::string> arguments{command};
  arguments.insert(arguments.end(), leading.begin(), leading.end());
  arguments.push_back(scene);
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  if (!has_output && command == "render")
    arguments.insert(arguments.end(), {"-o", (output / "frame.####.png").string()});
  if (command != "speed") arguments.push_back("--quiet");  // pace speed prints no progress

  int code = 0;
  std::string input_before, input_after;  // the input file is never written
  {
    const WorkingDirectory in_scenes(catalogue_dir / "scenes");
    if (fs::is_regular_file(scene)) input_before = pace::test::file_bytes(scene);
    code = run_captured(arguments, scratch.file("stdout"), scratch.file("stderr"));
    if (fs::is_regular_file(scene)) input_after = pace::test::file_bytes(scene);
  }
  const std::string err = pace::test::file_bytes(scratch.file("stderr"));
  INFO(where << ": pace " << command << " " << scene << (extra.empty() ? "" : " ...") << "\n  stderr: " << err);
  CHECK(input_before == input_after);
  CHECK(code == pace::cli::exit_bad_input);
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
  CHECK(err.find(expected) != std::string::npos);
  if (extra.empty()) CHECK(err.find(scene) != std::string::npos);
  CHECK(fs::is_empty(output));
}

}  // namespace

TEST_CASE("every catalogued bad input exits 2 with its one-line message and writes nothing", "[bad_input]") {
  const std::vector<Case> cases = read_catalogue();
  CHECK(cases.size() > 60);
  for (const Case& entry : cases)
    check_case(entry.command, entry.leading, entry.scene, entry.extra, entry.expected,
               "catalogue.txt:" + std::to_string(entry.line));
}

TEST_CASE("a scene file larger than the limit is refused before it is read", "[bad_input]") {
  // Made here rather than checked in: a 65 MiB scene file.
  ScratchDirectory scratch;
  const std::string huge = scratch.file("huge_file.json");
  {
    std::ofstream out(huge, std::ios::binary);
    out << R"({"objects": [], "pad": ")";
    const std::string block(1 << 20, 'x');
    for (int i = 0; i < 65; ++i) out << block;
    out << "\"}\n";
  }
  check_case("render", {}, huge, {}, "larger than the 64 MiB a scene file may have", "huge_file.json");
}

TEST_CASE("every catalogued warning: drawn (exit 0) with one warning line naming the file and the pointer",
          "[bad_input]") {
  std::ifstream in(catalogue_dir / "warnings.txt");
  REQUIRE(in);
  int number = 0, cases = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (trimmed(line).empty() || trimmed(line).front() == '#') continue;
    const auto bar = line.find('|');
    INFO("warnings.txt:" << number << ": " << line);
    REQUIRE(bar != std::string::npos);
    const std::string scene = trimmed(line.substr(0, bar)), expected = trimmed(line.substr(bar + 1));
    ScratchDirectory scratch;
    int code = 0;
    {
      const WorkingDirectory in_scenes(catalogue_dir / "scenes");
      code = run_captured({"render", scene, "-o", scratch.file("frame.####.png"), "--width", "32"},
                          scratch.file("stdout"), scratch.file("stderr"));
    }
    const std::string err = pace::test::file_bytes(scratch.file("stderr"));
    INFO("stderr: " << err);
    // stderr: the warning, then the progress lines ("frame 0 (1/1) -> ...").
    std::vector<std::string> warnings;
    std::istringstream lines(err);
    for (std::string text; std::getline(lines, text);) {
      if (text.rfind("frame ", 0) != 0) warnings.push_back(text);
    }
    CHECK(code == 0);
    CHECK(warnings.size() == 1);
    CHECK(err.find("pace render: warning: ") == 0);
    CHECK(err.find(expected) != std::string::npos);
    CHECK(fs::is_regular_file(scratch.file("frame.0000.png")));
    ++cases;
  }
  CHECK(cases >= 3);
}
