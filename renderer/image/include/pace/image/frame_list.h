#pragma once
// Frame list specifications as on render farm command lines: "1-48x2,60".

#include <string>
#include <vector>

namespace pace::image {

// Parses a comma-separated list of items, each "N" (one frame), "A-B" (A to B inclusive) or
// "A-BxS" (every S-th frame from A, not past B). Frames may be negative ("-5--1"); spaces around
// items are ignored. The result is sorted and without duplicates.
// Throws InputError naming the offending item for an empty list or item, a reversed
// range (A > B), a step below 1, a number that does not fit an int, or any other text.
std::vector<int> parse_frame_list(const std::string& spec);

// The shortest such list for ascending, distinct `frames` that parse_frame_list reads back as
// them: runs of consecutive frames as "A-B", runs of three or more with an even step as "A-BxS",
// everything else as single frames ("1-3,5-11x3,20"). Empty for no frames.
std::string format_frame_list(const std::vector<int>& frames);

}  // namespace pace::image
