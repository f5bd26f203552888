#pragma once
// Reading glTF 2.0 files (.gltf with .bin and images beside it, data: URIs, .glb) with tinygltf,
// every accessor, buffer view and index checked by pace before anything is read from a buffer.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "pace/gltf/asset_error.h"
#include "pace/gltf/gltf_asset.h"

namespace pace::gltf {

// Larger files are refused: more than a preview asset, or not an asset at all.
inline constexpr std::uint64_t max_asset_bytes = std::uint64_t{1} << 31;
// Every node's chain of parents is at most this deep (rigs are far shallower).
inline constexpr int max_node_depth = 256;

struct LoadOptions {
  double fps = 24;  // key times t (seconds) become frames t · fps
  // Whether URIs naming files beside the asset are read; when false (fuzzing), they are bad input.
  bool read_external_files = true;
};

// Reads the asset at `path`. Every problem — a truncated GLB, broken JSON, a reference or accessor
// out of range, a missing .bin or image, an index past a vertex count, a required extension pace
// lacks (Draco, meshopt, basisu, ...) — throws AssetError naming the file and the JSON pointer.
Asset load_gltf(const std::string& path, const LoadOptions& options = {});

// The same from bytes in memory (a .glb when they start with "glTF", else JSON); `file` names them in
// messages, and external files are looked for in its directory.
Asset parse_gltf(std::span<const std::uint8_t> bytes, const std::string& file, const LoadOptions& options = {});

// The object names of nodes (docs/gltf.md, "Names"): a node's `name` when it is not empty and no
// other node has it, else `name#index` (index into `node_names`); should such a name be another
// node's own name, that node gets `#index` too.
std::vector<std::string> object_names(const std::vector<std::string>& node_names);

// Whether `path` names a glTF asset by its extension (.gltf or .glb, any case).
bool is_gltf_path(const std::string& path);

}  // namespace pace::gltf
