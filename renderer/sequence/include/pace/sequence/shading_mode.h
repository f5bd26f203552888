#pragma once
// The words `pace render --shading` takes: the scene's own lights and materials, or each object in
// the colour of its speed (object_colors.h; the colours themselves come from pace_pictures). Here,
// beside the pipeline, so that the command line checks the word without loading the pictures.

#include <string>

namespace pace::sequence {

inline constexpr const char* shading_lit = "lit";
inline constexpr const char* shading_speed = "speed";

// Whether `word` asks for speed colours. Throws base::InputError for a word that is neither.
bool speed_shading_requested(const std::string& word);

}  // namespace pace::sequence
