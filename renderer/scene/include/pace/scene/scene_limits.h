#pragma once
// What a scene file may hold, defined once: the loader checks these, and docs/scene-format.md's
// table of limits is tested against them (tests/scene/test_documented_limits.cpp). The image
// limits (size, samples, shutter) are the renderer's own, pace/world/render_limits.h.
//
// They are tighter than anim's (pace/anim/knot.h): a scene is measured in scene units, frames and
// degrees, so a number beyond them is a mistake — and would overflow or underflow once multiplied
// through a hierarchy of transforms or divided by knot spacings.

#include <cstdint>

namespace pace::scene::scene_limits {

// Every number in a scene: 0, or a magnitude in [min_number_magnitude, max_number_magnitude].
inline constexpr double max_number_magnitude = 1e9;
inline constexpr double min_number_magnitude = 1e-12;

// Successive knot times (frames, or u for timing curves) and path parameters (u): closer than
// this, the slopes between them would be astronomically steep.
inline constexpr double min_knot_spacing = 1e-6;

// "fps", frames per second.
inline constexpr double min_fps = 1e-3;
inline constexpr double max_fps = 1e4;

// "frames": start and end within ±max_frame_number.
inline constexpr int max_frame_number = 1000000;

// The camera's "fov_y": strictly between 0 and this, degrees.
inline constexpr double max_fov_y_degrees = 180;

// Levels of "parent" above any object: every level multiplies transforms, and with magnitudes
// within max_number_magnitude this many keep them finite.
inline constexpr int max_hierarchy_depth = 32;

// Nested arrays and objects in the JSON text, checked before parsing so that hostile inputs
// cannot exhaust the stack of a recursive consumer.
inline constexpr int max_nesting_depth = 64;

// A scene file's size: larger than any hand-written or exported scene.
inline constexpr std::uintmax_t max_scene_bytes = std::uintmax_t{64} << 20;

// "arc_length": the adaptive method's "tolerance" and the chords method's "chords" per segment,
// bounded so that measuring a path takes at most moments and megabytes.
inline constexpr double min_arc_length_tolerance = 1e-12;
inline constexpr double max_arc_length_tolerance = 0.1;
inline constexpr int max_chords_per_segment = 1000;

}  // namespace pace::scene::scene_limits
