#pragma once
// The one step/speed loop of pace_measure, for path objects and glTF nodes alike.

#include "pace/measure/speed_samples.h"

namespace pace::measure {

// Fills each sample's step (to the next listed frame: the difference of s for an object without a
// parent, the world distance otherwise, as has_parent says), speed and screen step, gives the last
// sample the speed of the step into it, and summarises the steps.
void complete_steps(ObjectSpeed& result) noexcept;

}  // namespace pace::measure
