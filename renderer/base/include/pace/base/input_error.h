#pragma once
// Bad input: the user's file, option or argument is wrong, and the command line exits 2 with the
// message. Every check at a boundary (scene files, assets, options, frame lists, output patterns)
// throws this type or one derived from it (SceneError); anything else that escapes is pace's own
// fault and exits 1. It is a std::invalid_argument so that code and tests catching that still do.

#include <stdexcept>
#include <string>

namespace pace::base {

class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace pace::base
