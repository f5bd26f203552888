#include "pace/gltf/asset_error.h"

namespace pace::gltf {
namespace {

std::string format_message(const std::string& file, const std::string& place, const std::string& what) {
  return place.empty() ? file + ": " + what : file + ": " + place + ": " + what;
}

}  // namespace

AssetError::AssetError(std::string file, std::string place, std::string what)
    : InputError(format_message(file, place, what)),
      file_(std::move(file)),
      place_(std::move(place)),
      what_(std::move(what)) {}

}  // namespace pace::gltf
