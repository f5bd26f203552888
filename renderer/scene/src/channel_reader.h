#pragma once
// Reading anim channels from scene JSON: curves, scalar and vector channels, rotations.
// The syntax is documented in docs/scene-format.md ("Channels").

#include <map>
#include <string>
#include <vector>

#include "json_reader.h"
#include "pace/anim/channels.h"
#include "pace/anim/curve.h"
#include "pace/anim/rotation.h"

namespace pace::scene {

// The names of the scene's timing curves, so that channels can be checked against them.
using TimingNames = std::map<std::string, bool>;

// {"knots": [[u, value], [u, value, slope], {"u": .., "value": .., ...}], "slopes": .., ...}
anim::Curve read_curve(const JsonValue& value);

// A number (constant) or a curve object, optionally with "timing".
anim::ScalarChannel read_scalar_channel(const JsonValue& value, const TimingNames& timings);

// [x, y, z] (constant), [channel, channel, channel], or a curve object whose knot values are
// [x, y, z]. `what` names the quantity in messages ("scale", "colour").
anim::Vec3Channel read_vec3_channel(const JsonValue& value, const TimingNames& timings, bool is_color);

// {"type": "hinge", "axis": [..], "angle": channel} or {"type": "euler", "order": "ZX", "angles": [..]}
anim::RotationChannel read_rotation(const JsonValue& value, const TimingNames& timings);

// Fails at `value` if the last entry of `times` is less than scene_limits::min_knot_spacing after
// the one before.
void check_spacing(const JsonValue& value, const std::vector<double>& times, const char* what);

// The optional "timing" key of a channel object: the name of one of the scene's timing curves.
std::string read_timing_name(JsonObject& object, const TimingNames& timings);

}  // namespace pace::scene
