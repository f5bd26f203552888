#pragma once
// The header attributes pace writes into its image files and reads back: one name each, shared by
// the EXR and PNG encoders and the reader (docs/images.md).

namespace pace::image {

// Identical images must give identical files, so the file's date is not the wall clock. EXR keeps
// it as "capDate", PNG as its tIME chunk; OpenImageIO reads both back as "DateTime".
inline constexpr const char* fixed_date_time = "2000:01:01 00:00:00";
inline constexpr const char* frame_attribute = "pace:frame";
inline constexpr const char* scene_file_attribute = "pace:scene_file";
inline constexpr const char* frames_per_second_attribute = "FramesPerSecond";
// The scene background, so that a reader can put a straight-alpha PNG back over it.
inline constexpr const char* background_attribute = "pace:background";
// The colour space a PNG names in its text, which OpenImageIO reads back as the file's.
inline constexpr const char* colour_space_attribute = "oiio:ColorSpace";

}  // namespace pace::image
