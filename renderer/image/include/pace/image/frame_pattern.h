#pragma once
// Output file name patterns with a frame-number placeholder, as in Nuke, Houdini and printf.

#include <string>

namespace pace::image {

// Replaces every frame placeholder in `pattern` by `frame`:
//   "####" -> zero-padded to the run length ("0042"), a lone "#" -> four digits ("0042");
//   "@@@"  -> one digit per '@' ("042");
//   "%04d" -> printf zero padding, "%d" -> unpadded; "%%" -> a literal '%'.
// Negative frames keep their sign inside the width, as printf does ("####", -7 -> "-007").
// Throws InputError for any other '%' sequence, naming it and its position.
std::string expand_frame_pattern(const std::string& pattern, int frame);

// True if expand_frame_pattern would put the frame number somewhere (a '#', '@', "%d" or "%0Nd").
// Throws InputError for a malformed '%' sequence, like expand_frame_pattern.
bool has_frame_placeholder(const std::string& pattern);

}  // namespace pace::image
