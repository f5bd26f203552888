#pragma once
// The options of the review page, shared by `pace review` and `pace serve`.

#include "pace/review/review_page.h"

namespace pace::review {

struct PageOptions {
  int onion = default_onion_frames;         // frames before and after the current one
  int strobe_every = default_strobe_every;  // the strobe image: an exposure every N-th frame
};

}  // namespace pace::review
