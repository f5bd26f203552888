#pragma once
// Frame lists as the command line spells them: comma-separated items, each a frame ("60"),
// an inclusive range ("1-48") or a range with a step ("1-48x2" -> 1, 3, ..., 47).
// Frames may be negative ("-5--1"). Example: "1-48x2,60".

#include <string_view>
#include <vector>

namespace pace::cli {

// Ascending frames without duplicates. Throws std::invalid_argument naming the bad item
// (not a number, end before start, step not positive, empty list).
std::vector<int> parse_frame_list(std::string_view list);

}  // namespace pace::cli
