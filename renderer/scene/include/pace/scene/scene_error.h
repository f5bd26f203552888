#pragma once
// The one error type of scene loading: it names the file, the place (JSON pointer and,
// where the parser knows it, line:column) and what was expected.

#include <stdexcept>
#include <string>

#include "pace/base/input_error.h"

namespace pace::scene {

struct SourceLocation {
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based, in bytes
};

// Bad input (an InputError): the command line exits 2 with the message.
class SceneError : public base::InputError {
 public:
  // Message: "<file>:<line>:<column>: <pointer>: <what>" (line:column and pointer left out when unknown).
  SceneError(std::string file, std::string pointer, SourceLocation where, std::string what);

  const std::string& file() const noexcept { return file_; }
  const std::string& pointer() const noexcept { return pointer_; }
  SourceLocation location() const noexcept { return where_; }
  const std::string& what_expected() const noexcept { return what_; }

 private:
  std::string file_;
  std::string pointer_;
  SourceLocation where_;
  std::string what_;
};

}  // namespace pace::scene
