#pragma once
// tinygltf's reading of a checked glTF document into its Model, with pace's file callbacks (only the
// files the document names, resolved by pace) and its image callback (keeps the encoded bytes;
// pace decodes only the textures it uses). Internal to pace_gltf.

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include <tiny_gltf.h>

#include "json_checks.h"
#include "load_context.h"

namespace pace::gltf {

struct Document {
  tinygltf::Model model;
  std::map<int, std::vector<std::uint8_t>> encoded_images;  // by image index, as found in the file
};

// Reads `json_text` (and a GLB's `whole_glb`, whose container split_glb() checked) with tinygltf.
// A failure tinygltf reports becomes an AssetError with its first message.
Document read_document(std::span<const std::uint8_t> json_text, std::optional<std::span<const std::uint8_t>> whole_glb,
                       const ExternalFiles& files, const LoadContext& context);

}  // namespace pace::gltf
