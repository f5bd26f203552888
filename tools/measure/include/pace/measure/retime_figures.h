#pragma once
// pace retime's figures (docs/gltf-export.md, "What it prints"): the retime (pace_export's
// retime_gltf) with the node measured as `pace speed` measures it over the retimed frames, before
// (the asset the retime read) and after (the bytes it will write), and the one check that needs
// both: without an explicit scope, a retime that cannot change the node's world speed is refused.
// The command line and the Python module both call this; neither writes anything it refused.

#include <string>

#include "pace/export/gltf_retime.h"
#include "pace/measure/speed_samples.h"

namespace pace::measure {

struct RetimeFigures {
  exporter::RetimeResult result;
  ObjectSpeed before;  // the input
  ObjectSpeed after;   // the output bytes, read back as a file of that name would be
};

// A retime is refused as futile unless its world steps' deviation from the timing comes out at
// least this fraction below the input's (for constant speed that deviation is the cv of steps).
inline constexpr double min_world_deviation_gain = 1e-3;

// How far the world steps between `speed`'s frames are from the ones `timing` asks for: the RMS of
// (step − total · Δprogress) over the mean step, total the sum of the steps. For constant speed
// Δprogress is the same every frame and this is the cv of steps (population std / mean). 0 for no
// motion.
double world_deviation_from_timing(const ObjectSpeed& speed, const anim::DistanceTiming& timing) noexcept;

// Retimes (exporter::retime_gltf, whose InputErrors it passes on) and measures. With
// RetimeScope::unspecified, a retime whose warp was measured in the parent's space (an animated
// ancestor) and whose world deviation from the timing is not below the input's by
// min_world_deviation_gain is refused: gltf::AssetError naming the file and the node, with both
// figures, pointing to --scope animation (--scope node writes it anyway). `output` names the bytes in
// messages.
RetimeFigures retime_with_figures(const exporter::RetimeRequest& request, exporter::GltfContainer container,
                                  const std::string& output);

}  // namespace pace::measure
