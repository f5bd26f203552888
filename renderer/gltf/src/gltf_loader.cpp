#include "pace/gltf/gltf_loader.h"
#include "pace/gltf/gltf_model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>

#include <fmt/core.h>

#include "accessor_reader.h"
#include "animation_builder.h"
#include "glb_container.h"
#include "gltf_document.h"
#include "json_checks.h"
#include "material_table.h"
#include "mesh_builder.h"
#include "scene_graph.h"

namespace pace::gltf {
namespace fs = std::filesystem;

void LoadContext::warn(const std::string& text) const {
  if (warnings != nullptr && std::find(warnings->begin(), warnings->end(), text) == warnings->end()) {
    warnings->push_back(text);
  }
}

bool is_gltf_path(const std::string& path) {
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".gltf" || extension == ".glb";
}

namespace {

// The asset and the tinygltf document it was built from.
EditableAsset parse_editable(std::span<const std::uint8_t> bytes, const std::string& file, const LoadOptions& options) {
  EditableAsset result;
  Asset& asset = result.asset;
  asset.file = file;
  asset.fps = options.fps;
  LoadContext context{file, fs::path(file).parent_path(), options, &asset.warnings};
  if (!(options.fps > 0) || !std::isfinite(options.fps)) context.fail("", "the frame rate must be positive");

  const bool binary = is_glb(bytes);
  std::span<const std::uint8_t> json_text = bytes;
  std::optional<std::uint64_t> bin_bytes;
  if (binary) {
    const GlbChunks chunks = split_glb(bytes, context);
    json_text = chunks.json;
    bin_bytes = chunks.bin ? chunks.bin->size() : 0;
  }
  const ExternalFiles files = check_document(parse_json(json_text, context), bin_bytes, context);
  Document document = read_document(json_text, binary ? std::optional(bytes) : std::nullopt, files, context);

  const AccessorReader accessors(document.model, context);
  const MaterialTable materials(document, context);
  for (std::size_t i = 0; i < document.model.meshes.size(); ++i)
    asset.meshes.push_back(build_mesh(document, i, accessors, materials, context));
  build_scene_graph(document, accessors, asset, context);
  asset.animations = build_animations(document, accessors, asset, context);
  result.model = std::move(document.model);
  result.encoded_images = std::move(document.encoded_images);
  return result;
}

std::vector<std::uint8_t> read_asset_file(const std::string& path) {
  std::error_code error;
  if (!fs::exists(path, error)) throw AssetError(path, "", "no such file; expected a glTF asset (.gltf or .glb)");
  if (!fs::is_regular_file(path, error)) throw AssetError(path, "", "is not a file; expected a glTF asset");
  const std::uintmax_t size = fs::file_size(path, error);
  if (error) throw AssetError(path, "", "cannot be read");
  if (size > max_asset_bytes) {
    throw AssetError(path, "",
                     fmt::format("{} bytes is larger than the {} GiB an asset may have", size, max_asset_bytes >> 30));
  }
  std::vector<std::uint8_t> bytes(size);
  std::ifstream in(path, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size))) {
    throw AssetError(path, "", "cannot be read");
  }
  return bytes;
}

}  // namespace

Asset parse_gltf(std::span<const std::uint8_t> bytes, const std::string& file, const LoadOptions& options) {
  return parse_editable(bytes, file, options).asset;
}

Asset load_gltf(const std::string& path, const LoadOptions& options) {
  return parse_editable(read_asset_file(path), path, options).asset;
}

EditableAsset load_editable_gltf(const std::string& path, const LoadOptions& options) {
  return parse_editable(read_asset_file(path), path, options);
}

}  // namespace pace::gltf
