#pragma once
// What every step of reading one asset shares: where it came from, the options, and how it
// reports (internal to pace_gltf).

#include <filesystem>
#include <string>
#include <vector>

#include "pace/gltf/asset_error.h"
#include "pace/gltf/gltf_loader.h"

namespace pace::gltf {

struct LoadContext {
  std::string file;                 // as named in messages
  std::filesystem::path directory;  // where relative URIs point
  LoadOptions options;
  std::vector<std::string>* warnings = nullptr;

  // Bad input at a JSON pointer ("/accessors/3") or other place.
  [[noreturn]] void fail(const std::string& place, const std::string& what) const {
    throw AssetError(file, place, what);
  }
  // Each distinct warning once.
  void warn(const std::string& text) const;
};

// "/accessors/3"
inline std::string pointer(const char* array, std::size_t index) {
  return std::string("/") + array + "/" + std::to_string(index);
}

}  // namespace pace::gltf
