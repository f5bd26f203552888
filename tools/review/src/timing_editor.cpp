#include "pace/review/timing_editor.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <span>
#include <stdexcept>
#include <variant>

#include <fmt/core.h>

#include "pace/base/atomic_file.h"
#include "pace/base/json_text.h"
#include "pace/measure/speed_samples.h"
#include "pace/scene/scene_loader.h"
#include "timing_knots.h"

namespace pace::review {
namespace {

namespace fs = std::filesystem;
using ordered_json = nlohmann::ordered_json;

EditAnswer error_answer(int status, std::string message, std::string etag = {}) {
  return {status, {{"error", std::move(message)}}, std::move(etag)};
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read the scene file", file.string()));
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The scene file's text into `text`, or false with the reason there instead.
bool read_scene_text(const fs::path& file, std::string& text) {
  try {
    text = read_text(file);
    return true;
  } catch (const std::exception& e) {
    text = e.what();
    return false;
  }
}

std::vector<int> scene_frames(const scene::Scene& scene) {
  std::vector<int> frames;
  for (int frame = scene.frame_start; frame <= scene.frame_end; ++frame) frames.push_back(frame);
  return frames;
}

// The path object named `name`, or nothing.
std::optional<std::size_t> path_object(const scene::Scene& scene, const std::string& name) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].name == name && std::holds_alternative<anim::PositionMotion>(scene.objects[i].position))
      return i;
  return std::nullopt;
}

std::string unknown_name(const fs::path& file, TimingTarget target, const std::string& name) {
  return target == TimingTarget::object ? fmt::format("{}: no object named \"{}\" follows a path", file.string(), name)
                                        : fmt::format("{}: /timings: no timing named \"{}\"", file.string(), name);
}

// Where the edited value lives in the file's JSON: the object (or `timings`) holding it, and its key.
struct Slot {
  ordered_json* parent = nullptr;
  std::string key;
};

std::optional<Slot> find_slot(ordered_json& document, TimingTarget target, const std::string& name) {
  if (!document.is_object()) return std::nullopt;
  if (target == TimingTarget::named) {
    const auto timings = document.find("timings");
    if (timings == document.end() || !timings->is_object() || !timings->contains(name)) return std::nullopt;
    return Slot{&*timings, name};
  }
  const auto objects = document.find("objects");
  if (objects == document.end() || !objects->is_array()) return std::nullopt;
  for (ordered_json& object : *objects) {
    if (!object.is_object() || object.value("name", std::string()) != name) continue;
    const auto position = object.find("position");
    if (position == object.end() || !position->is_object() || !position->contains("path")) return std::nullopt;
    return Slot{&*position, "timing"};
  }
  return std::nullopt;
}

nlohmann::json knots_json(const std::vector<anim::DistanceKnot>& knots) {
  nlohmann::json result = nlohmann::json::array();
  for (const anim::DistanceKnot& knot : knots) result.push_back({knot.time, knot.distance});
  return result;
}

// A named timing's knots as [frame, u] pairs: the first two numbers of each knot the file writes.
nlohmann::json named_knots(const ordered_json& curve) {
  nlohmann::json result = nlohmann::json::array();
  if (!curve.is_object() || !curve.contains("knots") || !curve["knots"].is_array()) return result;
  for (const ordered_json& knot : curve["knots"])
    if (knot.is_array() && knot.size() >= 2 && knot[0].is_number() && knot[1].is_number())
      result.push_back({knot[0].get<double>(), knot[1].get<double>()});
  return result;
}

}  // namespace

std::string content_etag(std::string_view content) noexcept {
  std::uint64_t hash = 14695981039346656037ULL;  // FNV-1a 64-bit offset basis and prime
  for (const char c : content) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  return fmt::format("\"{:016x}\"", hash);
}

TimingEditor::TimingEditor(fs::path scene_file) : file_(std::move(scene_file)) {}

EditAnswer TimingEditor::get(TimingTarget target, const std::string& name) const {
  std::string text;
  if (!read_scene_text(file_, text)) return error_answer(500, text);
  const std::string etag = content_etag(text);
  try {
    const scene::Scene scene = scene::parse_scene(text, file_.string());
    ordered_json document = ordered_json::parse(text);
    const std::optional<Slot> slot = find_slot(document, target, name);
    const std::vector<int> frames = scene_frames(scene);
    if (target == TimingTarget::named) {
      if (!slot || !scene.timings.contains(name)) return error_answer(404, unknown_name(file_, target, name), etag);
      const anim::ParameterTiming& timing = scene.timings.find(name);
      nlohmann::json u = nlohmann::json::array();
      for (const int frame : frames) u.push_back(timing.parameter_at(frame));
      const ordered_json& curve = (*slot->parent)[slot->key];
      return {200,
              {{"name", name},
               {"timing", nlohmann::json::parse(curve.dump())},
               {"frames", frames},
               {"u", std::move(u)},
               {"knots", named_knots(curve)}},
              etag};
    }
    const std::optional<std::size_t> index = path_object(scene, name);
    if (!slot || !index) return error_answer(404, unknown_name(file_, target, name), etag);
    const measure::ObjectSpeed speed = measure::measure_object_speed(scene, *index, frames);
    nlohmann::json fraction = nlohmann::json::array();
    for (const measure::SpeedSample& sample : speed.samples)
      fraction.push_back(speed.length > 0 ? sample.s / speed.length : 0.0);
    const auto& motion = std::get<anim::PositionMotion>(scene.objects[*index].position);
    const anim::FrameInterval interval{static_cast<double>(scene.frame_start), static_cast<double>(scene.frame_end)};
    const auto timing = slot->parent->find(slot->key);
    return {
        200,
        {{"object", name},
         {"timing", timing == slot->parent->end() ? nlohmann::json(nullptr) : nlohmann::json::parse(timing->dump())},
         {"length", speed.length},
         {"frames", frames},
         {"fraction", std::move(fraction)},
         {"knots", knots_json(timing_knots(motion, interval))}},
        etag};
  } catch (const std::invalid_argument& e) {  // the file on disk does not load (being edited by hand)
    return error_answer(400, e.what(), etag);
  }
}

EditAnswer TimingEditor::timing_names() const {
  try {
    const std::string text = read_text(file_);
    const scene::Scene scene = scene::parse_scene(text, file_.string());
    return {200, {{"names", scene.timings.names()}}, content_etag(text)};
  } catch (const std::invalid_argument& e) {
    return error_answer(400, e.what());
  } catch (const std::exception& e) {
    return error_answer(500, e.what());
  }
}

EditAnswer TimingEditor::put(TimingTarget target, const std::string& name, const std::string& body,
                             const std::optional<std::string>& if_match) {
  const std::lock_guard lock(mutex_);
  std::string text;
  if (!read_scene_text(file_, text)) return error_answer(500, text);
  const std::string etag = content_etag(text);
  if (if_match && *if_match != etag && *if_match != "*") {
    return error_answer(
        409,
        fmt::format("{}: changed since it was read (ETag {}, now {}): load it again", file_.string(), *if_match, etag),
        etag);
  }
  const auto parsed = base::parse_json_text(body);
  if (const auto* failure = std::get_if<base::JsonParseFailure>(&parsed)) {
    const base::TextPlace place = base::place_in_text(body, failure->offset.value_or(body.size()));
    return error_answer(
        400, fmt::format("request body:{}:{}: invalid JSON: {}", place.line, place.column, failure->reason), etag);
  }
  const ordered_json value = ordered_json::parse(body);
  ordered_json document;
  try {
    document = ordered_json::parse(text);
  } catch (const nlohmann::json::exception&) {
    return error_answer(400, fmt::format("{}: the scene file is not valid JSON: fix it first", file_.string()), etag);
  }
  const std::optional<Slot> slot = find_slot(document, target, name);
  if (!slot) return error_answer(404, unknown_name(file_, target, name), etag);
  if (value.is_null() && target == TimingTarget::object)
    slot->parent->erase(slot->key);
  else
    (*slot->parent)[slot->key] = value;
  const std::string edited = document.dump(2) + "\n";
  try {
    (void)scene::parse_scene(edited, file_.string());  // the loader judges: its error names the pointer
  } catch (const std::invalid_argument& e) {
    return error_answer(400, e.what(), etag);
  }
  const auto* bytes = reinterpret_cast<const unsigned char*>(edited.data());
  try {
    base::write_file_atomically(file_, std::span(bytes, edited.size()));
  } catch (const std::exception& e) {
    return error_answer(500, e.what(), etag);
  }
  last_written_etag_ = content_etag(edited);
  return {200, {{"ok", true}}, last_written_etag_};
}

bool TimingEditor::holds_own_write() const {
  const std::lock_guard lock(mutex_);
  if (last_written_etag_.empty()) return false;
  try {
    return content_etag(read_text(file_)) == last_written_etag_;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace pace::review
