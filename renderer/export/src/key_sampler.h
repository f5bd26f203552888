#pragma once
// The one writer of glTF animation samplers (pace export and pace retime): a KeyTrack becomes an
// input accessor of key times (key_seconds, with min/max) and an output accessor — STEP values, or
// CUBICSPLINE in-tangent, value, out-tangent per key, tangents per second (glTF § Appendix C).

#include <tiny_gltf.h>

#include "gltf_buffer.h"
#include "pace/export/key_track.h"

namespace pace::exporter {

// Sets `sampler`'s input, output and interpolation (and nothing else: a retimed sampler keeps the
// rest of what the file had). `times_accessor` >= 0 is an accessor already written by this
// function for the same times and fps, shared instead of writing them again. Rotations are
// normalised (a unit quaternion in float too); weights' output is SCALAR, one per target per key.
void write_key_sampler(const KeyTrack& track, double fps, GltfBuffer& buffer, tinygltf::AnimationSampler& sampler,
                       int times_accessor = -1);

}  // namespace pace::exporter
