// FileWatcher: a watched file written in place, replaced by a rename or removed is a change;
// other files in the same directory are not.
#include <catch2/catch.hpp>

#include <filesystem>

#include <poll.h>

#include "pace/review/file_watcher.h"
#include "scratch_directory.h"

using namespace pace::review;
using pace::test::ScratchDirectory;
using pace::test::write_text;

namespace {

// Waits up to a second for inotify to have something, then asks the watcher.
bool changed_soon(FileWatcher& watcher) {
  pollfd descriptor{watcher.descriptor(), POLLIN, 0};
  ::poll(&descriptor, 1, 1000);
  return watcher.changed();
}

}  // namespace

TEST_CASE("FileWatcher sees watched files written, replaced and removed", "[review]") {
  const ScratchDirectory directory;
  std::filesystem::create_directories(directory.path() / "meshes");
  const std::string scene = directory.file("scene.json");
  const std::string mesh = directory.file("meshes/tile.obj");
  write_text(scene, "{}");
  write_text(mesh, "v 0 0 0");
  write_text(directory.file("other.txt"), "x");
  FileWatcher watcher;
  watcher.watch({scene, mesh});
  CHECK_FALSE(watcher.changed());

  write_text(scene, "{\"fps\": 24}");
  CHECK(changed_soon(watcher));
  CHECK_FALSE(watcher.changed());  // read once

  write_text(directory.file("other.txt"), "y");
  CHECK_FALSE(changed_soon(watcher));

  write_text(directory.file("scene.json.new"), "{}");
  std::filesystem::rename(directory.file("scene.json.new"), scene);
  CHECK(changed_soon(watcher));

  std::filesystem::remove(mesh);
  CHECK(changed_soon(watcher));

  watcher.watch({scene});  // the mesh is no longer named
  write_text(mesh, "v 1 0 0");
  CHECK_FALSE(changed_soon(watcher));
}
