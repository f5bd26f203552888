#include "pace/sequence/output_files.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <string_view>

#include <fmt/core.h>
#include <unistd.h>

#include "pace/base/input_error.h"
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

bool is_complete_image(const std::string& path) {
  if (!fs::is_regular_file(path)) return false;
  // A PNG ends with its IEND chunk; checking for it first spares libpng's complaints about
  // truncated files on stderr.
  if (fs::path(path).extension() == ".png") {
    constexpr std::string_view iend{"IEND\xae\x42\x60\x82", 8};
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in || in.tellg() < static_cast<std::streamoff>(iend.size())) return false;
    in.seekg(-static_cast<std::streamoff>(iend.size()), std::ios::end);
    std::string tail(iend.size(), '\0');
    in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
    if (tail != iend) return false;
  }
  try {
    image::read_image(path);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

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
    bool complete = is_complete_image(path);
    if (complete && !required_channels.empty()) {
      const std::vector<std::string> present = image::read_channel_names(path);
      for (const std::string& channel : required_channels)
        complete = complete && std::find(present.begin(), present.end(), channel) != present.end();
    }
    if (!complete) missing.push_back(frame);
  }
  return missing;
}

}  // namespace pace::sequence
