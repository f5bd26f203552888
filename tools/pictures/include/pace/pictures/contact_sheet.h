#pragma once
// A contact sheet: the frames of a sequence in a grid, each labelled with its number, so spacing and
// poses can be read across a whole shot at once. `pace sheet` and `pace farm check --sheet` make it.

#include <vector>

#include "pace/pictures/plot_canvas.h"
#include "pace/pictures/plot_sequence.h"

namespace pace::pictures {

// The frames, `columns` to a row (0: about square), each `cell_width` pixels wide keeping its
// aspect (0: the frames' own width). Frames are read one at a time. Throws base::InputError
// for no frames, or naming a frame that is unreadable or not the size of the first.
Canvas make_contact_sheet(const std::vector<SequenceFrame>& frames, int columns = 0, int cell_width = 0);

}  // namespace pace::pictures
