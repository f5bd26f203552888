#pragma once
// The review page's options as flags, for `pace review` and `pace serve`.

#include <limits>

#include <CLI/CLI.hpp>

#include "pace/review/page_options.h"

namespace pace::cli {

inline void add_page_options(CLI::App& command, review::PageOptions& options) {
  command.add_option("--onion", options.onion, "Onion skin: frames before and after the current one (O toggles)")
      ->check(CLI::Range(0, review::max_onion_frames))
      ->capture_default_str();
  command.add_option("--strobe-every", options.strobe_every, "Strobe image: an exposure every N-th frame")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()))
      ->capture_default_str();
}

}  // namespace pace::cli
