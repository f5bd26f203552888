#pragma once
// Bad input in a glTF file: names the file and the JSON pointer (or the GLB byte offset).

#include <string>

#include "pace/base/input_error.h"

namespace pace::gltf {

class AssetError : public base::InputError {
 public:
  // Message "<file>: <place>: <what>" (the place left out when empty).
  AssetError(std::string file, std::string place, std::string what);

  const std::string& file() const noexcept { return file_; }
  const std::string& place() const noexcept { return place_; }
  const std::string& what_expected() const noexcept { return what_; }

 private:
  std::string file_;
  std::string place_;
  std::string what_;
};

}  // namespace pace::gltf
