#include "pace/sequence/output_files.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <fmt/core.h>
#include <unistd.h>

#include "pace/base/input_error.h"
#include "pace/image/frame_file_check.h"
#include "pace/image/frame_pattern.h"

namespace pace::sequence {
namespace fs = std::filesystem;

void check_output_pattern(const std::string& pattern, const std::vector<int>& frames) {
  if (pattern.empty()) throw base::InputError("output pattern is empty");
  if (frames.size() > 1 && !image::has_frame_placeholder(pattern)) {
    throw base::InputError(
        fmt::format("output \"{}\" has no frame placeholder (####, @ or %04d) but {} frames are to be rendered",
                    pattern, frames.size()));
  }
  const fs::path first = image::expand_frame_pattern(pattern, frames.empty() ? 0 : frames.front());
  std::string extension = first.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".exr" && extension != ".png") {
    throw base::InputError(fmt::format("output \"{}\": expected a .exr or .png file name", pattern));
  }
  fs::path directory = first.parent_path();
  if (directory.empty()) directory = ".";
  std::error_code error;
  fs::create_directories(directory, error);
  if (error) {
    throw base::InputError(
        fmt::format("output directory \"{}\" cannot be created: {}", directory.string(), error.message()));
  }
  if (!fs::is_directory(directory) || ::access(directory.c_str(), W_OK | X_OK) != 0) {
    throw base::InputError(fmt::format("output directory \"{}\" is not writable", directory.string()));
  }
  if (fs::is_directory(first)) {
    throw base::InputError(fmt::format("output \"{}\" is a directory, expected a file name", first.string()));
  }
}

std::string default_output_pattern(const std::string& scene_file) {
  return fmt::format("out/{}.####.exr", fs::path(scene_file).stem().string());
}

bool is_complete_image(const std::string& path) { return image::check_frame_file(path).complete; }

namespace {

constexpr std::array<std::pair<const char*, image::ExrCompression>, 8> exr_compressions{{
    {"none", image::ExrCompression::none},
    {"zip", image::ExrCompression::zip},
    {"zips", image::ExrCompression::zips},
    {"piz", image::ExrCompression::piz},
    {"rle", image::ExrCompression::rle},
    {"pxr24", image::ExrCompression::pxr24},
    {"b44", image::ExrCompression::b44},
    {"dwaa", image::ExrCompression::dwaa},
}};

}  // namespace

std::string exr_compression_names() {
  std::string list;
  for (const auto& [text, value] : exr_compressions) list += (list.empty() ? "" : ", ") + std::string(text);
  return list;
}

image::ExrCompression parse_exr_compression(const std::string& name) {
  for (const auto& [text, value] : exr_compressions)
    if (name == text) return value;
  throw base::InputError(fmt::format("EXR compression \"{}\": expected one of {}", name, exr_compression_names()));
}

std::vector<int> frames_missing_on_disk(const std::string& pattern, const std::vector<int>& frames,
                                        const std::vector<std::string>& required_channels) {
  std::vector<int> missing;
  for (const int frame : frames) {
    const std::string path = image::expand_frame_pattern(pattern, frame);
    const image::FrameFileCheck check = image::check_frame_file(path);
    bool complete = check.complete;
    for (const std::string& channel : required_channels)
      complete = complete && std::find(check.channels.begin(), check.channels.end(), channel) != check.channels.end();
    if (!complete) missing.push_back(frame);
  }
  return missing;
}

}  // namespace pace::sequence
