#pragma once
// The words for curves' and paths' enums, in each enum's order: the one vocabulary of scene files
// (docs/scene-format.md) and the Python module (pace.anim). `user` slopes have no word: a knot
// that gives its slope makes it user.

#include <array>
#include <string_view>

namespace pace::anim {

inline constexpr std::array<std::string_view, 4> slope_rule_names{"catmull-rom", "flat", "linear", "monotone"};
inline constexpr std::array<std::string_view, 3> interpolation_names{"hermite", "linear", "step"};
inline constexpr std::array<std::string_view, 2> extrapolation_names{"held", "linear"};
// Path's factories: catmull_rom, hermite, bspline.
inline constexpr std::array<std::string_view, 3> path_type_names{"catmull-rom", "hermite", "bspline"};

}  // namespace pace::anim
