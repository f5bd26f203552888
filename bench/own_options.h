#pragma once
// A benchmark program's own options taken out of argv before Google Benchmark reads the rest.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace pace::bench {

// Calls take(arg, value) for every argument; `value()` reads the argument after it (throwing
// std::invalid_argument when there is none), and take returns whether `arg` was its own. The
// arguments it did not take stay in argv, in order, and argc counts them.
template <class Take>
void take_own_options(int& argc, char** argv, Take take) {
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&] {
      if (i + 1 >= argc) throw std::invalid_argument("missing value after " + arg);
      return std::string(argv[++i]);
    };
    if (!take(arg, value)) rest.push_back(argv[i]);
  }
  argc = static_cast<int>(rest.size());
  for (int i = 0; i < argc; ++i) argv[i] = rest[static_cast<std::size_t>(i)];
}

}  // namespace pace::bench
