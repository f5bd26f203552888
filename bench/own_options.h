#pragma once
// A benchmark program's own options taken out of argv before Google Benchmark reads the rest.

#include <charconv>
#include <cstddef>
#include <cstdio>
#include <functional>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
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

// The values after one option, read in turn; each read throws std::invalid_argument naming the
// option when the value is missing or is not what was asked for.
class OptionValues {
 public:
  OptionValues(std::string_view option, std::function<std::string()> next) : option_(option), next_(std::move(next)) {}

  std::string text() const { return next_(); }
  int integer() const {
    const std::string value = text();
    const char* end = value.data() + value.size();
    int parsed = 0;
    const auto [stop, error] = std::from_chars(value.data(), end, parsed);
    if (value.empty() || error != std::errc{} || stop != end)
      throw std::invalid_argument(std::string(option_) + " expects a whole number, not '" + value + "'");
    return parsed;
  }

 private:
  std::string_view option_;
  std::function<std::string()> next_;
};

// One option of a benchmark program: its name and how its values set the program's Options.
template <class Options>
struct OwnOption {
  std::string_view name;
  void (*read)(Options& options, const OptionValues& values);
};

// The options in `table` taken out of argv (take_own_options) into a default Options. On a bad
// one prints "program: reason" and returns nothing: the program then exits 2.
template <class Options>
std::optional<Options> read_own_options(const char* program, int& argc, char** argv,
                                        std::initializer_list<OwnOption<Options>> table) {
  Options options;
  try {
    take_own_options(argc, argv, [&](const std::string& arg, const auto& value) {
      for (const OwnOption<Options>& option : table) {
        if (arg != option.name) continue;
        option.read(options, OptionValues(option.name, value));
        return true;
      }
      return false;
    });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return std::nullopt;
  }
  return options;
}

}  // namespace pace::bench
