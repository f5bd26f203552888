#pragma once
// The options of the review page, shared by `pace review` and `pace serve`.

#include <limits>

#include <CLI/CLI.hpp>

#include "pace/review/review_page.h"

namespace pace::review {

struct PageOptions {
  int onion = default_onion_frames;
  int strobe_every = default_strobe_every;
};

inline void add_page_options(CLI::App& command, PageOptions& options) {
  command.add_option("--onion", options.onion, "Onion skin: frames before and after the current one (O toggles)")
      ->check(CLI::Range(0, max_onion_frames))
      ->capture_default_str();
  command.add_option("--strobe-every", options.strobe_every, "Strobe image: an exposure every N-th frame")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()))
      ->capture_default_str();
}

}  // namespace pace::review
