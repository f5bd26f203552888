#pragma once
// The timing editor of `pace serve`'s page, on the scene file's side: what GET and PUT
// /api/timing/NAME (an object's `position.timing`) and /api/named-timing/NAME (a curve of the
// scene's `timings`) read and write. The scene loader is the one judge of an edit: an edited text
// it refuses is answered 400 with its one-line error (file, JSON pointer, line:column) and the
// file is left untouched. A write replaces the file atomically (base/atomic_file.h), its keys in
// their original order (nlohmann::ordered_json), only the edited value changed as parsed JSON.

#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace pace::review {

// An answer of the edit routes: an HTTP status, a JSON body and the file's ETag after it.
struct EditAnswer {
  int status = 200;
  nlohmann::json body;
  std::string etag;  // of the file as it now is; empty when it could not be read
};

// A strong ETag of a file's content: its 64-bit FNV-1a hash, quoted, in hex.
[[nodiscard]] std::string content_etag(std::string_view content) noexcept;

// What an edit route edits.
enum class TimingTarget {
  object,  // objects[i].position.timing of the path object named NAME (a distance timing)
  named,   // timings[NAME] (a scalar curve u(t))
};

class TimingEditor {
 public:
  explicit TimingEditor(std::filesystem::path scene_file);

  // {"object"|"name": NAME, "timing": <as the file writes it, or null>, "length": L (objects),
  // "frames": [...], "fraction": [s/L per frame] (objects, as pace speed measures) or "u": [...]
  // (named), "knots": [[frame, value], ...] (the knots the editor shows and drags)}; 404 for an
  // unknown NAME, 400 when the file does not load.
  [[nodiscard]] EditAnswer get(TimingTarget target, const std::string& name) const;

  // {"names": [the scene's named timings, sorted]}; 400 when the file does not load.
  [[nodiscard]] EditAnswer timing_names() const;

  // Sets the value to `body` (JSON text; null removes an object's timing key, back to the default)
  // and writes the file. 409 when `if_match` names another ETag than the file's; 400 for a body
  // that is not JSON or an edit the loader refuses; 404 for an unknown NAME. Edits are serialised.
  EditAnswer put(TimingTarget target, const std::string& name, const std::string& body,
                 const std::optional<std::string>& if_match);

  // True when the scene file now holds what this editor wrote last: the watcher's event of its own
  // write, already reloaded.
  [[nodiscard]] bool holds_own_write() const;

  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }

 private:
  std::filesystem::path file_;
  mutable std::mutex mutex_;
  std::string last_written_etag_;  // guarded by mutex_
};

}  // namespace pace::review
