#include "output_check.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <fmt/core.h>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <string_view>

#include <unistd.h>

#include "pace/renderer/frame_pattern.h"

namespace pace::cli {
namespace fs = std::filesystem;

void check_image_settings(int width, int height, int samples, double shutter) {
  constexpr int max_side = 16384;
  if (width < 1 || width > max_side) {
    throw std::invalid_argument(fmt::format("image width {}: expected 1 to {} pixels", width, max_side));
  }
  if (height < 1 || height > max_side) {
    throw std::invalid_argument(fmt::format("image height {}: expected 1 to {} pixels", height, max_side));
  }
  if (samples < 1 || samples > 1024) {
    throw std::invalid_argument(fmt::format("samples {}: expected 1 to 1024 per pixel", samples));
  }
  if (!std::isfinite(shutter) || shutter < 0 || shutter > 1) {
    throw std::invalid_argument(fmt::format("shutter {}: expected 0 to 1 frames", shutter));
  }
}

void check_output_pattern(const std::string& pattern, const std::vector<int>& frames) {
  if (pattern.empty()) throw std::invalid_argument("output pattern is empty");
  if (frames.size() > 1 && !render::has_frame_placeholder(pattern)) {
    throw std::invalid_argument(
        fmt::format("output \"{}\" has no frame placeholder (####, @ or %04d) but {} frames are to be rendered",
                    pattern, frames.size()));
  }
  const fs::path first = render::expand_frame_pattern(pattern, frames.empty() ? 0 : frames.front());
  std::string extension = first.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".exr" && extension != ".png") {
    throw std::invalid_argument(fmt::format("output \"{}\": expected a .exr or .png file name", pattern));
  }
  fs::path directory = first.parent_path();
  if (directory.empty()) directory = ".";
  std::error_code error;
  fs::create_directories(directory, error);
  if (error) {
    throw std::invalid_argument(
        fmt::format("output directory \"{}\" cannot be created: {}", directory.string(), error.message()));
  }
  if (!fs::is_directory(directory) || ::access(directory.c_str(), W_OK | X_OK) != 0) {
    throw std::invalid_argument(fmt::format("output directory \"{}\" is not writable", directory.string()));
  }
  if (fs::is_directory(first)) {
    throw std::invalid_argument(fmt::format("output \"{}\" is a directory, expected a file name", first.string()));
  }
}

std::vector<int> scene_frame_range(const render::Scene& scene) {
  std::vector<int> frames;
  for (int f = scene.frame_start; f <= scene.frame_end; ++f) frames.push_back(f);
  return frames;
}

int remove_stale_temporaries(const std::string& pattern, int frame) {
  fs::path directory = fs::path(render::expand_frame_pattern(pattern, frame)).parent_path();
  if (directory.empty()) directory = ".";
  constexpr std::string_view marker = ".pace-tmp-";
  int removed = 0;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    const auto at = name.find(marker);
    if (name.empty() || name[0] != '.' || at == std::string::npos) continue;
    const long pid = std::strtol(name.c_str() + at + marker.size(), nullptr, 10);
    const bool running = pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
    if (running) continue;
    std::error_code ignored;
    if (fs::remove(entry.path(), ignored)) ++removed;
  }
  return removed;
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
    render::read_image(path);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

render::ExrCompression parse_exr_compression(const std::string& name) {
  using render::ExrCompression;
  static const std::array<std::pair<const char*, ExrCompression>, 8> names{{
      {"none", ExrCompression::none},
      {"zip", ExrCompression::zip},
      {"zips", ExrCompression::zips},
      {"piz", ExrCompression::piz},
      {"rle", ExrCompression::rle},
      {"pxr24", ExrCompression::pxr24},
      {"b44", ExrCompression::b44},
      {"dwaa", ExrCompression::dwaa},
  }};
  std::string list;
  for (const auto& [text, value] : names) {
    if (name == text) return value;
    list += (list.empty() ? "" : ", ") + std::string(text);
  }
  throw std::invalid_argument(fmt::format("EXR compression \"{}\": expected one of {}", name, list));
}

}  // namespace pace::cli
