#pragma once
// A glTF file as pace read it (load_gltf) together with tinygltf's Model of the same bytes, for
// tools that edit an asset and write it back (pace retime). Including this header needs tinygltf
// (link TinyGLTF::TinyGLTF); the rest of pace_gltf keeps tinygltf private.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "pace/gltf/gltf_asset.h"
#include "pace/gltf/gltf_loader.h"

namespace pace::gltf {

struct EditableAsset {
  Asset asset;            // as load_gltf gives it
  tinygltf::Model model;  // every buffer's bytes loaded; images not decoded (Image::image empty)
  // The encoded bytes (PNG, JPEG, ...) of every image that was not in a buffer view (a data: URI or
  // a file beside the asset), by image index.
  std::map<int, std::vector<std::uint8_t>> encoded_images;
};

// Reads and checks the asset at `path` as load_gltf does (the same AssetError for bad input).
EditableAsset load_editable_gltf(const std::string& path, const LoadOptions& options = {});

}  // namespace pace::gltf
