#pragma once
// A retime's timing and scope from the words a person gives: `pace retime`'s options and
// `pace.retime`'s keywords are checked here, once, with one wording; each names its own arguments
// (docs/gltf-export.md, "pace retime").

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pace/anim/distance_timing.h"
#include "pace/export/gltf_retime.h"

namespace pace::exporter {

// What was given; absent parts take the defaults (RetimeTiming's ease fractions, the sine ease).
struct RetimeTimingWords {
  std::string type;                 // the scene format's words: constant-speed, ease-in-out, distance-time, parametric
  std::optional<std::string> ease;  // ease-in-out's ease: sine or constant-acceleration
  std::optional<double> ease_in, ease_out;               // constant-acceleration: fractions of the frames
  std::optional<std::vector<anim::DistanceKnot>> knots;  // distance-time: (frame, fraction of the length)
};

// How each part is called where it was given, for messages (the command line's by default).
struct RetimeTimingArguments {
  std::string timing = "--timing";
  std::string ease = "--ease";
  std::string ease_in = "--ease-in";
  std::string ease_out = "--ease-out";
  std::string knots_example = "KNOTS after it, e.g. 0:0,12:0.3,48:1";  // how to give distance-time's knots
};

// The timing type words and the ease words, in the order the docs list them.
const std::vector<std::string>& retime_timing_type_words();
const std::vector<std::string>& retime_ease_words();

// The timing the words name; an InputError naming the argument otherwise: an unknown word, knots
// missing or given to another type, an ease or its fractions given where they do not apply,
// fractions outside [0, 1] or summing over 1. Knot values are checked against the frames later,
// by retime_gltf.
RetimeTiming retime_timing_from(const RetimeTimingWords& words, const RetimeTimingArguments& arguments = {});

// The timing over the frames retimed [A, B] (pace retime, pace.anim.TimeWarp, the Blender add-on).
// Throws std::invalid_argument when distance-time's knots do not start at A and end at B, or (anim's
// check) their times do not increase or their fractions decrease.
anim::DistanceTiming retime_timing_over(const RetimeTiming& timing, anim::FrameInterval frames);

// The scope a word names (node, animation); an InputError naming `argument` for another word.
RetimeScope retime_scope_from(std::string_view word, std::string_view argument);

}  // namespace pace::exporter
